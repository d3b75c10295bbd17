#version 410
// Phong: the vertex shader only prepares the vectors, lighting is per fragment.

layout(std140) uniform LightSourceParameters {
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

in vec4 Vertex;
in vec3 Normal;
in vec4 TexCoord;

out vec3 normalCam;
out vec3 viewDir;
out vec3 lightDir0;
out vec3 lightDir1;
out vec3 lightDir2;
out vec3 spotAxis0;
out vec3 spotAxis1;
out vec3 spotAxis2;
out vec2 uv;

void main()
{
    vec4 posCam4 = matrVisu * matrModel * Vertex;
    vec3 posCam = posCam4.xyz;
    gl_Position = matrProj * posCam4;

    normalCam = matrNormale * Normal;
    viewDir = -posCam;

    lightDir0 = (matrVisu * LightSource.position[0]).xyz - posCam;
    lightDir1 = (matrVisu * LightSource.position[1]).xyz - posCam;
    lightDir2 = (matrVisu * LightSource.position[2]).xyz - posCam;

    // spot axes, pointing back to the light (camera space)
    spotAxis0 = mat3(matrVisu) * -LightSource.spotDirection[0];
    spotAxis1 = mat3(matrVisu) * -LightSource.spotDirection[1];
    spotAxis2 = mat3(matrVisu) * -LightSource.spotDirection[2];

    // texture slides along s with time
    uv = vec2(TexCoord.s + tempsGlissement, TexCoord.t);
}
