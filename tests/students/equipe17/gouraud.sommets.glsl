#version 410

// ----- Illumination de GOURAUD : tout le calcul se fait ici, au sommet -----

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

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec4 TexCoord;

out vec4 gAmbDiff;
out vec4 gSpec;
out vec2 gCoordTex;

void main( void )
{
    mat4 MV  = matrVisu * matrModel;
    mat4 MVP = matrProj * MV;
    mat3 V3  = mat3( matrVisu );          // pour les directions des spots

    vec4 P = MV * Vertex;                 // position dans le repère caméra
    gl_Position = MVP * Vertex;

    vec3 N = normalize( matrNormale * Normal );
    vec3 O = normalize( -P.xyz );

    Apport total;
    total.ambDiff = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    total.spec    = vec4( 0.0 );

    for ( int j = 0; j < NB_LUMIERES; j++ )
    {
        vec3 L = normalize( ( matrVisu * LightSource.position[j] ).xyz - P.xyz );

        // facteur du spot (1 pour une source ponctuelle)
        float facteur = 1.0;
        if ( utiliseSpot )
        {
            vec3 D = normalize( V3 * -LightSource.spotDirection[j] );
            float cosGamma = dot( L, D );
            facteur = utiliseDirect
                    ? smoothstep( COS_OUTER, COS_DELTA, cosGamma )
                    : ( cosGamma > COS_DELTA ? pow( cosGamma, LightSource.spotExponent ) : 0.0 );
        }

        Apport a;
        a.ambDiff = FrontMaterial.ambient * LightSource.ambient[j];
        a.spec    = vec4( 0.0 );
        float NL  = dot( N, L );
        if ( NL > 0.0 )
        {
            a.ambDiff += FrontMaterial.diffuse * LightSource.diffuse[j] * NL;
            float s = TERME_SPEC( L, N, O );
            if ( s > 0.0 )
                a.spec = FrontMaterial.specular * LightSource.specular[j] * pow( s, FrontMaterial.shininess );
        }

        // le spot module toute la contribution de la source, ambiante comprise
        total.ambDiff += facteur * a.ambDiff;
        total.spec    += facteur * a.spec;
    }

    // la saturation se fera dans le nuanceur de fragments
    gAmbDiff  = total.ambDiff;
    gSpec     = total.spec;
    gCoordTex = GLISSEMENT( TexCoord.st );
}
