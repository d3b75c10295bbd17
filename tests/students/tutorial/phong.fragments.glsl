#version 410
// ---------------------------------------------------------------------------
//  Phong shading -- fragment stage
//  Per-fragment lighting, optional bump (normal texture) and spots.
// ---------------------------------------------------------------------------

#define NUM_LIGHTS 3

layout(std140) uniform LightSourceParameters {
    vec4  ambient[NUM_LIGHTS];
    vec4  diffuse[NUM_LIGHTS];
    vec4  specular[NUM_LIGHTS];
    vec4  position[NUM_LIGHTS];
    vec3  spotDirection[NUM_LIGHTS];
    float spotExponent;
    float spotAngleOuverture;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout(std140) uniform MaterialParameters {
    vec4  emission;
    vec4  ambient;
    vec4  diffuse;
    vec4  specular;
    float shininess;
} FrontMaterial;

layout(std140) uniform LightModelParameters {
    vec4 ambient;
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif {
    int   typeIllumination;
    bool  utiliseSpot;
    bool  utiliseBlinn;
    bool  utiliseDirect;
    bool  afficheNormales;
    float tempsGlissement;
    int   iTexCoul;
    int   iTexNorm;
};

uniform mat4 matrVisu;
uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in VertexData {
    vec3 normal;
    vec3 toEye;
    vec3 toLight[NUM_LIGHTS];
    vec2 uv;
} fin;

out vec4 FragColor;

struct LightView {
    vec3 toLight;   // L
    vec3 axis;      // D : the spot's axis, pointing back towards the light
};

struct Surface {
    vec3 normal;    // N
    vec3 toEye;     // O
};

// Specular cosine: Phong (R.V) or Blinn (H.N).
float specularCosine(Surface s, vec3 L, bool blinn)
{
    if (blinn) {
        vec3 H = normalize(L + s.toEye);
        return dot(H, s.normal);
    }
    vec3 R = reflect(-L, s.normal);
    return dot(R, s.toEye);
}

// Spot cone factor (Appendix D.3).
float spotFactor(LightView lv, float cutoffDeg, float exponent, bool direct3D)
{
    float cosGamma = dot(lv.toLight, lv.axis);
    float cosDelta = cos(radians(cutoffDeg));
    if (direct3D) {
        float cosOuter = pow(cosDelta, 1.01 + exponent / 2.0);
        return smoothstep(cosOuter, cosDelta, cosGamma);
    }
    return (cosGamma > cosDelta) ? pow(cosGamma, exponent) : 0.0;
}

// Ambient + diffuse + specular of one light, before the spot factor.
vec4 shadeOneLight(Surface s, vec3 L,
                   vec4 lightAmbient, vec4 lightDiffuse, vec4 lightSpecular,
                   vec4 matAmbient, vec4 matDiffuse, vec4 matSpecular,
                   float shininess, bool blinn)
{
    vec4 result = lightAmbient * matAmbient;
    float NdotL = dot(s.normal, L);
    if (NdotL > 0.0) {
        result += lightDiffuse * matDiffuse * NdotL;
        float c = specularCosine(s, L, blinn);
        if (c > 0.0)
            result += lightSpecular * matSpecular * pow(c, shininess);
    }
    return result;
}

// Simplified bump mapping (Appendix D.2): the texel encodes a normal
// perturbation in [0,1]^3 that we bring back to [-1,1]^3.
vec3 perturbNormal(vec3 N, vec3 texel)
{
    vec3 dN = normalize((texel - 0.5) * 2.0);
    return normalize(N + dN);
}

void main()
{
    vec4 albedo = texture(laTextureCoul, fin.uv);
    if (length(albedo.rgb) < 0.5)
        discard;                        // dark texels become holes

    Surface surf;
    surf.normal = normalize(fin.normal);
    if (!gl_FrontFacing)
        surf.normal = -surf.normal;     // light the inside of the holes too
    if (iTexNorm != 0)
        surf.normal = perturbNormal(surf.normal, texture(laTextureNorm, fin.uv).rgb);
    surf.toEye = normalize(fin.toEye);

    vec4 color = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;

    for (int i = 0; i < NUM_LIGHTS; ++i) {
        LightView lv;
        lv.toLight = normalize(fin.toLight[i]);
        lv.axis    = normalize(mat3(matrVisu) * -LightSource.spotDirection[i]);

        vec4 contribution = shadeOneLight(surf, lv.toLight,
                                          LightSource.ambient[i], LightSource.diffuse[i], LightSource.specular[i],
                                          FrontMaterial.ambient, FrontMaterial.diffuse, FrontMaterial.specular,
                                          FrontMaterial.shininess, utiliseBlinn);
        if (utiliseSpot)
            contribution *= spotFactor(lv, LightSource.spotAngleOuverture, LightSource.spotExponent, utiliseDirect);
        color += contribution;
    }

    FragColor = clamp(color, 0.0, 1.0) * albedo;

    if (afficheNormales)
        FragColor = vec4(surf.normal * 0.5 + 0.5, 1.0);
}
