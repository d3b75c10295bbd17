#version 410

// Gouraud: the lighting is evaluated here, once per vertex, in camera
// space (Appendix D); the fragment shader interpolates the colour and
// applies the colour texture.

layout(std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];      // world space
    vec3 spotDirection[3]; // world space, from the light outwards
    float spotExponent;
    float spotAngleOuverture; // degrees
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout(std140) uniform MaterialParameters
{
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

layout(std140) uniform LightModelParameters
{
    vec4 ambient; // global ambient light
    bool twoSide; // back faces lit with the flipped normal
} LightModel;

layout(std140) uniform varsUnif
{
    int typeIllumination; // 0: Gouraud, 1: Phong
    bool utiliseSpot;     // spots rather than point lights
    bool utiliseBlinn;    // Blinn rather than Phong specular
    bool utiliseDirect;   // Direct3D rather than OpenGL spot
    bool afficheNormales; // normals as colours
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

out Attribs {
    vec4 couleur;    // front face
    vec4 couleurDos; // back face, when LightModel.twoSide
    vec2 texCoord;
} AttribsOut;

// A vector shorter than 1e-6 is treated as zero rather than normalised.
vec3 unitaire(vec3 v, vec3 secours)
{
    float l2 = dot(v, v);
    return l2 > 1e-12 ? v * inversesqrt(l2) : secours;
}

// Appendix D.3, with cos(delta) kept in [0, 1] so pow never sees a
// negative base, and a hard step where the soft edge has no width.
float facteurSpot(vec3 L, vec3 D)
{
    float cosGamma = dot(L, D);
    float cosInner = max(cos(radians(LightSource.spotAngleOuverture)), 0.0);
    float c = max(LightSource.spotExponent, 0.0);
    if (utiliseDirect)
    {
        float cosOuter = cosInner > 0.0 ? pow(cosInner, 1.01 + c / 2.0) : 0.0;
        if (cosInner - cosOuter < 1e-6)
            return cosGamma > cosInner ? 1.0 : 0.0;
        return smoothstep(cosOuter, cosInner, cosGamma);
    }
    return cosGamma > cosInner ? pow(cosGamma, c) : 0.0;
}

vec4 calculerReflexion(int j, vec3 lumiDir, vec3 N, vec3 O)
{
    vec3 L = unitaire(lumiDir, vec3(0.0));
    vec4 coul = FrontMaterial.ambient * LightSource.ambient[j];
    float NdotL = dot(N, L);
    if (NdotL > 0.0)
    {
        coul += FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;
        float s = utiliseBlinn ? dot(unitaire(L + O, N), N) : dot(reflect(-L, N), O);
        if (s > 0.0)
            coul += FrontMaterial.specular * LightSource.specular[j]
                    * pow(s, max(FrontMaterial.shininess, 0.0));
    }
    if (utiliseSpot)
    {
        vec3 D = unitaire(mat3(matrVisu) * -LightSource.spotDirection[j], vec3(0.0));
        coul *= facteurSpot(L, D);
    }
    float d = length(lumiDir);
    float attenuation = 1.0 / max(LightSource.constantAttenuation
                                  + LightSource.linearAttenuation * d
                                  + LightSource.quadraticAttenuation * d * d, 1.0);
    return coul * attenuation;
}

vec4 eclairage(vec3 pos, vec3 N)
{
    vec3 O = unitaire(-pos, vec3(0.0, 0.0, 1.0));
    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for (int j = 0; j < 3; j++)
    {
        vec3 lumiDir = (matrVisu * LightSource.position[j]).xyz - pos;
        coul += calculerReflexion(j, lumiDir, N, O);
    }
    return clamp(coul, 0.0, 1.0);
}

void main()
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;
    vec3 N = unitaire(matrNormale * Normal, vec3(0.0, 0.0, 1.0));

    AttribsOut.couleur = afficheNormales ? vec4(0.5 + 0.5 * N, 1.0) : eclairage(pos, N);
    AttribsOut.couleurDos = LightModel.twoSide && !afficheNormales
        ? eclairage(pos, -N) : AttribsOut.couleur;
    AttribsOut.texCoord = TexCoord.st;
}
