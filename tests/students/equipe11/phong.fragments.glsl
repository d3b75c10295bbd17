#version 410

// TP3 - Phong: lighting per fragment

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

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in vec3 vPos;
in vec3 vNormal;
in vec3 vLight[3];
in vec2 vUV;

out vec4 FragColor;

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

// bump mapping (D.2): normal variation stored in [0,1]
vec3 bumpDelta(vec2 uv)
{
    vec3 c = texture(laTextureNorm, uv).rgb;
    return normalize((c - 0.5) * 2.0);
}

void main()
{
    vec3 N = vNormal;
    if (iTexNorm != 0) N += bumpDelta(vUV);
    N = normalize(N);
    vec3 V = normalize(-vPos);

    vec4 color = lighting(vPos, N, V, vLight);

    vec4 texel = texture(laTextureCoul, vUV);   // white when there is no texture
    if (iTexCoul != 0 && length(texel.rgb) < 0.5) discard;
    color *= texel;

    FragColor = afficheNormales ? vec4(0.5 + 0.5 * N, 1.0) : color;
}
