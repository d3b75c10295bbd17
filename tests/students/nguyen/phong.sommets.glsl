#version 410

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

out Attribs {
    vec3 N;
    vec3 O;
    vec3 L[3];
    vec3 D[3];
    vec2 texCoord;
} AttribsOut;

void main()
{
    vec4 p = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * p;

    AttribsOut.N = matrNormale * Normal;
    AttribsOut.O = -p.xyz;
    for (int j = 0; j < 3; j++) {
        AttribsOut.L[j] = (matrVisu * LightSource.position[j]).xyz - p.xyz;
        AttribsOut.D[j] = mat3(matrVisu) * -LightSource.spotDirection[j];
    }
    AttribsOut.texCoord = TexCoord.st + vec2(tempsGlissement, 0.0);
}
