#version 410

// TP3 - Gouraud: lighting computed per vertex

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

out vec4 vColor;
out vec2 vUV;

// spot cone factor, D = spot axis (towards the light), L = towards the light
float spotFactor(vec3 D, vec3 L)
{
    float cosGamma = dot(L, D);
    float cosDelta = cos(radians(LightSource.spotAngleOuverture));
    float c = LightSource.spotExponent;
    if (utiliseDirect) {
        float cosOuter = pow(cosDelta, 1.01 + c / 2.0);
        return smoothstep(cosOuter, cosDelta, cosGamma);
    }
    return (cosGamma > cosDelta) ? pow(cosGamma, c) : 0.0;
}

// diffuse + specular of light i (no ambient), all vectors unit length
vec4 shade(int i, vec3 N, vec3 L, vec3 V)
{
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) return vec4(0.0);

    vec4 diff = LightSource.diffuse[i] * FrontMaterial.diffuse * NdotL;

    // Phong: R.V   Blinn: H.N
    float s = utiliseBlinn ? dot(normalize(L - V), N)
                           : dot(reflect(-L, N), V);
    vec4 spec = (s > 0.0) ? LightSource.specular[i] * FrontMaterial.specular * pow(s, FrontMaterial.shininess)
                          : vec4(0.0);
    return diff + spec;
}

// everything together: global ambient + the 3 lights
vec4 lighting(vec3 pos, vec3 N, vec3 V, vec3 Lvec[3])
{
    vec4 color = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for (int i = 0; i < 3; i++) {
        vec3 L = normalize(Lvec[i]);
        color += LightSource.ambient[i] * FrontMaterial.ambient;
        float f = 1.0;
        if (utiliseSpot) {
            vec3 D = normalize(mat3(matrVisu) * -LightSource.spotDirection[i]);
            f = spotFactor(D, L);
        }
        color += f * shade(i, N, L, V);
    }
    return clamp(color, 0.0, 1.0);
}

void main()
{
    vec4 posCam = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCam;

    vec3 pos = posCam.xyz;
    vec3 N = normalize(matrNormale * Normal);
    vec3 V = normalize(-pos);
    vec3 Lvec[3];
    for (int i = 0; i < 3; i++)
        Lvec[i] = (matrVisu * LightSource.position[i]).xyz - pos;

    vColor = lighting(pos, N, V, Lvec);
    vUV = TexCoord.st + vec2(tempsGlissement, 0.0);   // slide along s
}
