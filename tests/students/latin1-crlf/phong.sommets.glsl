#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - nuanceur de sommets de Phong
// Ici on ne fait que préparer les vecteurs (repère de la caméra) ; l'éclairage
// est fait au fragment. Les vecteurs ne sont pas normalisés ici : c'est fait après l'interpolation.

// ---- Blocs de variables uniformes (UBO), même ordre que dans main.cpp ----
layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];          // repère du monde
    vec3 spotDirection[3];     // repère du monde (pas unitaire !)
    float spotExponent;
    float spotAngleOuverture;  // en degrés (°)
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
    vec4 ambient;   // ambiante globale
    bool twoSide;   // éclairage des deux côtés (pas utilisé)
} LightModel;

layout (std140) uniform varsUnif
{
    int typeIllumination;   // 0 : Gouraud, 1 : Phong
    bool utiliseSpot;       // « y »
    bool utiliseBlinn;      // « r »
    bool utiliseDirect;     // « d »
    bool afficheNormales;   // « n »
    float tempsGlissement;  // décalage de la texture
    int iTexCoul;           // « t »
    int iTexNorm;           // « e »
};

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out VS_OUT
{
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} vs_out;

void main()
{
    vec4 posCamera = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCamera;

    vs_out.normale = matrNormale * Normal;
    vs_out.obsVec = -posCamera.xyz;   // = (0 - pos) : vers la caméra
    for ( int i = 0; i < 3; i++ )
    {
        vs_out.lumiDir[i] = ( matrVisu * LightSource.position[i] ).xyz - posCamera.xyz;
        vs_out.spotDir[i] = mat3( matrVisu ) * -LightSource.spotDirection[i];
    }

    // la texture glisse vers l'est : on soustrait le temps à s (le soleil se lève à l'est)
    vs_out.texCoord = vec2( TexCoord.s - tempsGlissement, TexCoord.t );
}
