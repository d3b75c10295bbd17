#version 410

// ----- Illumination de GOURAUD : couleurs interpolées, texture appliquée ici -----

/*
 * ============================================================
 *  Blocs de variables uniformes (UBO) fournis par l'application
 * ============================================================
 */
#define NB_LUMIERES 3

layout (std140) uniform LightSourceParameters
{
    vec4  ambient[NB_LUMIERES];
    vec4  diffuse[NB_LUMIERES];
    vec4  specular[NB_LUMIERES];
    vec4  position[NB_LUMIERES];      // repère du monde
    vec3  spotDirection[NB_LUMIERES]; // repère du monde (non normalisé)
    float spotExponent;               // c
    float spotAngleOuverture;         // delta, en degrés
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout (std140) uniform MaterialParameters
{
    vec4  emission;
    vec4  ambient;
    vec4  diffuse;
    vec4  specular;
    float shininess;
} FrontMaterial;

layout (std140) uniform LightModelParameters
{
    vec4 ambient;
    bool twoSide;
} LightModel;

layout (std140) uniform varsUnif
{
    int   typeIllumination;
    bool  utiliseSpot;
    bool  utiliseBlinn;
    bool  utiliseDirect;
    bool  afficheNormales;
    float tempsGlissement;
    int   iTexCoul;
    int   iTexNorm;
};

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

/*
 * ============================================================
 *  Macros de l'illumination (annexe D)
 * ============================================================
 */
#define SATURER(x)          clamp( (x), 0.0, 1.0 )
// D.1 : Phong = R.O, Blinn = B.N
#define TERME_SPEC(L,N,O)   ( utiliseBlinn ? dot( normalize( (L) + (O) ), (N) ) \
                                           : dot( reflect( -(L), (N) ), (O) ) )
// D.3 : cos(delta), et cos(theta_outer) = cos(delta)^(1.01 + c/2)
#define COS_DELTA           max( cos( radians( LightSource.spotAngleOuverture ) ), 0.0 )
#define COS_OUTER           pow( COS_DELTA, 1.01 + LightSource.spotExponent / 2.0 )
// texture qui glisse selon s (la Terre tourne vers l'est)
#define GLISSEMENT(st)      ( (st) - vec2( tempsGlissement, 0.0 ) )
// un texel foncé devient transparent
#define TEXEL_FONCE(t)      ( length( (t).rgb ) < 0.5 )

// ce que chaque source apporte, séparé en deux pour la texture
struct Apport
{
    vec4 ambDiff;   // ambiant + diffus (sera multiplié par le texel)
    vec4 spec;      // spéculaire (ajouté après la texture)
};

uniform sampler2D laTextureCoul;

in vec4 gAmbDiff;
in vec4 gSpec;
in vec2 gCoordTex;

out vec4 FragColor;

void main( void )
{
    vec4 texel = ( iTexCoul != 0 ) ? texture( laTextureCoul, gCoordTex ) : vec4( 1.0 );
    if ( TEXEL_FONCE( texel ) ) discard;

    // texel x (ambiant + diffus) + spéculaire
    FragColor = SATURER( texel * SATURER( gAmbDiff ) + gSpec );
}
