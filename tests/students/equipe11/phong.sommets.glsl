#version 410

// TP3 - Phong: only the vectors here, lighting in the fragment shader

layout(std140) uniform LightSourceParameters {
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];       // world space
    vec3 spotDirection[3];  // world space
    float spotExponent;
    float spotAngleOuverture;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout(std140) uniform MaterialParameters {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

layout(std140) uniform LightModelParameters {
    vec4 ambient;
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif {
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

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec4 TexCoord;

out vec3 vPos;
out vec3 vNormal;
out vec3 vLight[3];
out vec2 vUV;

void main()
{
    vec4 posCam = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCam;

    vPos = posCam.xyz;
    vNormal = matrNormale * Normal;
    for (int i = 0; i < 3; i++)
        vLight[i] = (matrVisu * LightSource.position[i]).xyz - vPos;
    vUV = TexCoord.st + vec2(tempsGlissement, 0.0);   // slide along s
}
