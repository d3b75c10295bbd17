#version 410

// Phong: lighting per fragment in camera space (Appendix D), the colour
// texture sliding eastwards with its dark texels discarded (Part 2), and
// the simplified bump of Appendix D.2 (Part 3b).

layout(std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];
    vec3 spotDirection[3];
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
    vec4 ambient;
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif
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

uniform mat4 matrVisu;

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in Attribs {
    vec3 normale;
    vec3 lumiDir[3];
    vec3 obsVec;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

// A vector shorter than 1e-6 is treated as zero rather than normalised.
vec3 unitaire(vec3 v, vec3 secours)
{
    float l2 = dot(v, v);
    return l2 > 1e-12 ? v * inversesqrt(l2) : secours;
}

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

// Appendix D.2: dN from the texel, N = normalize(N + dN); a mid-grey
// texel or dN = -N keeps N.
vec3 modifierNormale(vec3 N, vec2 st)
{
    vec3 couleur = texture(laTextureNorm, st).rgb;
    vec3 dN = unitaire((couleur - 0.5) * 2.0, vec3(0.0));
    return unitaire(N + dN, N);
}

void main()
{
    vec2 st = AttribsIn.texCoord - vec2(tempsGlissement, 0.0);

    vec4 texelCoul = vec4(1.0);
    if (iTexCoul != 0)
    {
        texelCoul = texture(laTextureCoul, st);
        if (length(texelCoul.rgb) < 0.5)
            discard;
    }

    vec3 N = unitaire(AttribsIn.normale, vec3(0.0, 0.0, 1.0));
    if (LightModel.twoSide && !gl_FrontFacing)
        N = -N;
    if (iTexNorm != 0)
        N = modifierNormale(N, st);

    vec3 O = unitaire(AttribsIn.obsVec, vec3(0.0, 0.0, 1.0));
    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for (int j = 0; j < 3; j++)
        coul += calculerReflexion(j, AttribsIn.lumiDir[j], N, O);
    coul = clamp(coul, 0.0, 1.0);

    FragColor = afficheNormales ? vec4(0.5 + 0.5 * N, 1.0) : coul * texelCoul;
}
