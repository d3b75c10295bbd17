#version 410

// Phong : on passe les vecteurs, l'illumination est faite par fragment

layout(std140) uniform LightSourceParameters {
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];        // repère du monde
    vec3 spotDirection[3];   // repère du monde
    float spotExponent;
    float spotAngleOuverture; // en degrés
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

out VS_OUT {
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} vs_out;

const int NLUMI = 3;

void main()
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;

    vs_out.normale = matrNormale * Normal;

    // vecteurs unitaires vers l'observateur et vers les lumières
    vs_out.obsVec = normalize( -pos );
    for ( int j = 0; j < NLUMI; j++ )
    {
        vs_out.lumiDir[j] = normalize( ( matrVisu * LightSource.position[j] ).xyz - pos );
        vs_out.spotDir[j] = normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] );
    }

    vs_out.texCoord = TexCoord.st;
}
