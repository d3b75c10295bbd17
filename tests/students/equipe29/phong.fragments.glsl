#version 410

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
    vec4 ambient;
    bool twoSide;
} LightModel;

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

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in vec3 pos;
in vec3 nor;
in vec2 tc;

out vec4 FragColor;

// facteur du spot i pour la direction L (unitaire, vers la lumiere)
float spot(int i, vec3 L)
{
    vec3 D = normalize(mat3(matrVisu) * LightSource.spotDirection[i]);
    float cosG = dot(L, D);
    float cosD = cos(radians(LightSource.spotAngleOuverture));
    float c = LightSource.spotExponent;

    if (utiliseDirect == true)
        return smoothstep(pow(cosD, 1.01 + c / 2.0), cosD, cosG);
    if (cosG > cosD)
        return pow(cosG, c);
    return 0.0;
}

// couleur au point P (repere camera) de normale N (unitaire)
vec4 eclairer(vec3 P, vec3 N)
{
    vec3 O = normalize(-P);
    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;

    for (int i = 0; i < 3; i++)
    {
        vec3 L = normalize((matrVisu * LightSource.position[i]).xyz - P);
        float f = (utiliseSpot == true) ? spot(i, L) : 1.0;

        coul += FrontMaterial.ambient * LightSource.ambient[i];

        float NL = dot(N, L);
        if (NL > 0.0)
        {
            coul += f * FrontMaterial.diffuse * LightSource.diffuse[i] * NL;

            float s;
            if (utiliseBlinn == true) s = dot(normalize(L + O), N);
            else                      s = dot(reflect(-L, N), O);
            if (s > 0.0)
                coul += f * FrontMaterial.specular * LightSource.specular[i] * pow(s, FrontMaterial.shininess);
        }
    }
    return clamp(coul, 0.0, 1.0);
}

void main()
{
    vec4 texel = vec4(1.0);
    if (iTexCoul > 0)
    {
        texel = texture(laTextureCoul, tc);
        if (length(texel.rgb) < 0.5) discard;
    }

    vec3 N = normalize(nor);
    if (iTexNorm > 0)
    {
        vec3 dN = normalize((texture(laTextureNorm, tc).rgb - 0.5) * 2.0);
        N = normalize(N + dN);
    }

    FragColor = texel * eclairer(pos, N);
}
