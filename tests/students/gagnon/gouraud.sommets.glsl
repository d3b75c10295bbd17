#version 410

layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];
    vec3 spotDirection[3];
    float spotExponent;
    float spotAngleOuverture;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout (std140) uniform MaterialParameters
{
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

layout (std140) uniform LightModelParameters
{
    vec4 ambient;
    bool twoSide;
} LightModel;

layout (std140) uniform varsUnif
{
    int typeIllumination;
    bool utiliseSpot;
    bool utiliseBlinn;
    bool utiliseDirect;
    bool afficheNormales;
    float tempsGlissement;
    int iTexCoul;
    int iTexNorm;
};

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

// ---- macros d'illumination ----
#define NB_SOURCES 3
#define LS  LightSource
#define MAT FrontMaterial
#define EN_CAMERA(p)        ( matrVisu * (p) ).xyz
#define AMBIANT_GLOBAL      ( MAT.emission + MAT.ambient * LightModel.ambient )
#define AMBIANT(j)          ( MAT.ambient * LS.ambient[j] )
#define DIFFUS(j,NL)        ( MAT.diffuse * LS.diffuse[j] * (NL) )
#define SPECULAIRE(j,s)     ( MAT.specular * LS.specular[j] * pow( (s), MAT.shininess ) )
#define S_PHONG(L,N,O)      dot( reflect( -(L), (N) ), (O) )
#define S_BLINN(L,N,O)      dot( normalize( (L) + (O) ), (N) )
#define S_SPEC(L,N,O)       ( utiliseBlinn ? S_BLINN(L,N,O) : S_PHONG(L,N,O) )
// ---- macros des spots (annexe D.3) ----
#define AXE_SPOT(j)         normalize( mat3(matrVisu) * -LS.spotDirection[j] )
#define COS_DELTA           cos( radians( LS.spotAngleOuverture ) )
#define COS_OUTER           pow( COS_DELTA, 1.01 + LS.spotExponent / 2.0 )
#define SPOT_OPENGL(cg)     ( (cg) > COS_DELTA ? pow( (cg), LS.spotExponent ) : 0.0 )
#define SPOT_D3D(cg)        smoothstep( COS_OUTER, COS_DELTA, (cg) )
#define SPOT(cg)            ( utiliseDirect ? SPOT_D3D(cg) : SPOT_OPENGL(cg) )

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    vec3 pos = EN_CAMERA( matrModel * Vertex );
    gl_Position = matrProj * vec4( pos, 1.0 );

    vec3 N = normalize( matrNormale * Normal );
    vec3 O = normalize( -pos );

    // Gouraud : tout le calcul est fait au sommet
    vec4 c = AMBIANT_GLOBAL;
    for ( int j = 0 ; j < NB_SOURCES ; ++j )
    {
        vec3 L = normalize( EN_CAMERA( LS.position[j] ) - pos );
        float f = utiliseSpot ? SPOT( dot( L, AXE_SPOT(j) ) ) : 1.0;

        c += AMBIANT(j);
        float NL = dot( N, L );
        if ( NL > 0.0 )
        {
            c += f * DIFFUS( j, NL );
            float s = S_SPEC( L, N, O );
            if ( s > 0.0 ) c += f * SPECULAIRE( j, s );
        }
    }
    AttribsOut.couleur = c;   // clamp fait dans le nuanceur de fragments
    AttribsOut.texCoord = TexCoord.st;
}
