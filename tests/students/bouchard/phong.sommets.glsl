#version 410

// ===== blocs de variables uniformes (UBO) =====
layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];      // repere du monde
    vec3 spotDirection[3]; // repere du monde
    float spotExponent;
    float spotAngleOuverture; // en degres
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

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir0, lumiDir1, lumiDir2;
    vec3 spotDir0, spotDir1, spotDir2;
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    vec4 posCam = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCam;
    vec3 pos = posCam.xyz;

    // ===== vecteurs a interpoler (normalises dans le nuanceur de fragments) =====
    AttribsOut.normale = matrNormale * Normal;
    AttribsOut.obsVec  = -pos;
    AttribsOut.lumiDir0 = ( matrVisu * LightSource.position[0] ).xyz - pos;
    AttribsOut.lumiDir1 = ( matrVisu * LightSource.position[1] ).xyz - pos;
    AttribsOut.lumiDir2 = ( matrVisu * LightSource.position[2] ).xyz - pos;
    AttribsOut.spotDir0 = mat3( matrVisu ) * -LightSource.spotDirection[0];
    AttribsOut.spotDir1 = mat3( matrVisu ) * -LightSource.spotDirection[1];
    AttribsOut.spotDir2 = mat3( matrVisu ) * -LightSource.spotDirection[2];

    // ===== texture qui glisse en s =====
    AttribsOut.texCoord = vec2( TexCoord.s - tempsGlissement, TexCoord.t );
}
