#version 410

// INF2705 TP3 -- Phong : on prépare les vecteurs qui seront interpolés.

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

in vec4 Vertex;
in vec3 Normal;
in vec2 TexCoord;

out Attribs {
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;

    vec3 pos = posVisu.xyz;

    AttribsOut.normale = matrNormale * Normal;   // normalisée dans le nuanceur de fragments
    AttribsOut.obsVec = -pos;
    for ( int j = 0 ; j < 3 ; ++j )
        AttribsOut.lumiDir[j] = ( matrVisu * LightSource.position[j] ).xyz - pos;

    AttribsOut.texCoord = TexCoord - vec2( tempsGlissement, 0.0 );
}
