#version 410

layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];      // repère du monde
    vec3 spotDirection[3]; // repère du monde
    float spotExponent;
    float spotAngleOuverture; // en degrés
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
    bool utiliseBlinn;
    bool utiliseSpot;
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
    vec4 couleur;      // émission + ambiantes
    vec3 normale;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec3 obsVec;
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;

    AttribsOut.normale = matrNormale * Normal;
    AttribsOut.obsVec = -pos;

    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int j = 0 ; j < 3 ; j++ )
    {
        AttribsOut.lumiDir[j] = ( matrVisu * LightSource.position[j] ).xyz - pos;
        AttribsOut.spotDir[j] = mat3( matrVisu ) * -LightSource.spotDirection[j];
        coul += FrontMaterial.ambient * LightSource.ambient[j];
    }
    AttribsOut.couleur = coul;

    AttribsOut.texCoord = TexCoord.st - vec2( tempsGlissement, 0.0 );
}
