#version 410

// Phong: the vertex shader only passes the camera-space vectors on; the
// fragment shader lights each fragment.

layout(std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];      // world space
    vec3 spotDirection[3]; // world space, from the light outwards
    float spotExponent;
    float spotAngleOuverture;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec4 TexCoord;

out Attribs {
    vec3 normale;    // camera space, not normalised
    vec3 lumiDir[3]; // towards each light, camera space
    vec3 obsVec;     // towards the eye
    vec2 texCoord;
} AttribsOut;

void main()
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;

    AttribsOut.normale = matrNormale * Normal;
    for (int j = 0; j < 3; j++)
        AttribsOut.lumiDir[j] = (matrVisu * LightSource.position[j]).xyz - pos;
    AttribsOut.obsVec = -pos;
    AttribsOut.texCoord = TexCoord.st;
}
