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

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec4 couleur;      // partie ambiante (calculée ici, une fois)
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} AttribsOut;

void main()
{
    gl_Position = matrProj * matrVisu * matrModel * Vertex;
    vec3 pos = vec3( matrVisu * matrModel * Vertex );

    // ambiante : emission + ambiante globale + ambiante de chaque source
    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int i = 0; i < 3; i++ )
        coul += FrontMaterial.ambient * LightSource.ambient[i];
    AttribsOut.couleur = coul;

    AttribsOut.normale = matrNormale * Normal;
    AttribsOut.obsVec = -pos;
    for ( int i = 0; i < 3; i++ )
    {
        AttribsOut.lumiDir[i] = vec3( matrVisu * LightSource.position[i] ) - pos;
        AttribsOut.spotDir[i] = mat3( matrVisu ) * -LightSource.spotDirection[i];
    }
    AttribsOut.texCoord = TexCoord.st;
}
