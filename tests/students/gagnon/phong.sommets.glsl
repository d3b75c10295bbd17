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

#define NB_SOURCES 3
#define EN_CAMERA(p)        ( matrVisu * (p) ).xyz

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec3 lumiDir[NB_SOURCES];
    vec3 spotDir[NB_SOURCES];
    vec3 normale;
    vec3 obsVec;
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    vec3 pos = EN_CAMERA( matrModel * Vertex );
    gl_Position = matrProj * vec4( pos, 1.0 );

    AttribsOut.normale = matrNormale * Normal;
    AttribsOut.obsVec  = -pos;
    for ( int j = 0 ; j < NB_SOURCES ; ++j )
    {
        AttribsOut.lumiDir[j] = EN_CAMERA( LightSource.position[j] ) - pos;
        AttribsOut.spotDir[j] = mat3( matrVisu ) * -LightSource.spotDirection[j];
    }
    AttribsOut.texCoord = TexCoord.st;
}
