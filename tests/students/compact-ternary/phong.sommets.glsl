#version 410

#define NB_LUMIERES 3

layout(std140) uniform LightSourceParameters {
    vec4 ambient[NB_LUMIERES], diffuse[NB_LUMIERES], specular[NB_LUMIERES];
    vec4 position[NB_LUMIERES];
    vec3 spotDirection[NB_LUMIERES];
    float spotExponent, spotAngleOuverture;
    float constantAttenuation, linearAttenuation, quadraticAttenuation;
} LightSource;

layout(std140) uniform MaterialParameters {
    vec4 emission, ambient, diffuse, specular;
    float shininess;
} FrontMaterial;

layout(std140) uniform LightModelParameters {
    vec4 ambient;
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif {
    int typeIllumination;
    bool utiliseSpot, utiliseBlinn, utiliseDirect, afficheNormales;
    float tempsGlissement;
    int iTexCoul, iTexNorm;
};

uniform mat4 matrModel, matrVisu, matrProj;
uniform mat3 matrNormale;

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec2 TexCoord;

out vec3 vN, vO;
out vec3 vL[NB_LUMIERES], vD[NB_LUMIERES];
out vec2 vST;

void main()
{
    vec3 p = ( matrVisu * matrModel * Vertex ).xyz;
    gl_Position = matrProj * vec4( p, 1.0 );

    vN = matrNormale * Normal;
    vO = -p;
    for ( int j = 0; j < NB_LUMIERES; ++j )
    {
        vL[j] = ( matrVisu * LightSource.position[j] ).xyz - p;
        vD[j] = mat3( matrVisu ) * -LightSource.spotDirection[j];
    }
    vST = TexCoord;
}
