#version 410
// ---------------------------------------------------------------------------
//  Gouraud shading -- vertex stage
//  All lighting is evaluated here, per vertex, in eye (camera) space.
//  The lighting helpers are pure functions: they only see their arguments.
// ---------------------------------------------------------------------------

#define NUM_LIGHTS 3

layout(std140) uniform LightSourceParameters {
    vec4  ambient[NUM_LIGHTS];
    vec4  diffuse[NUM_LIGHTS];
    vec4  specular[NUM_LIGHTS];
    vec4  position[NUM_LIGHTS];      // world space
    vec3  spotDirection[NUM_LIGHTS]; // world space, pointing away from the light
    float spotExponent;
    float spotAngleOuverture;        // degrees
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

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec4 TexCoord;

out VertexData {
    vec4 color;     // lit colour, not clamped yet
    vec2 uv;
} vout;

// One light as seen from the shaded point (all unit vectors, eye space).
struct LightView {
    vec3 toLight;   // L : from the point to the light
    vec3 axis;      // D : the spot's axis, pointing back towards the light
};

struct Surface {
    vec3 normal;    // N
    vec3 toEye;     // O (or V in most tutorials)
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

void main()
{
    vec4 eyePos = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * eyePos;

    Surface surf;
    surf.normal = normalize(matrNormale * Normal);
    surf.toEye  = normalize(-eyePos.xyz);

    // scene-wide terms, counted once
    vec4 color = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;

    for (int i = 0; i < NUM_LIGHTS; ++i) {
        LightView lv;
        lv.toLight = normalize((matrVisu * LightSource.position[i]).xyz - eyePos.xyz);
        lv.axis    = normalize(mat3(matrVisu) * -LightSource.spotDirection[i]);

        vec4 contribution = shadeOneLight(surf, lv.toLight,
                                          LightSource.ambient[i], LightSource.diffuse[i], LightSource.specular[i],
                                          FrontMaterial.ambient, FrontMaterial.diffuse, FrontMaterial.specular,
                                          FrontMaterial.shininess, utiliseBlinn);
        if (utiliseSpot)
            contribution *= spotFactor(lv, LightSource.spotAngleOuverture, LightSource.spotExponent, utiliseDirect);
        color += contribution;
    }

    vout.color = color;   // clamped in the fragment stage
    // scroll along s: with the sphere's mapping, "- time" turns the Earth eastwards
    vout.uv = TexCoord.st - vec2(tempsGlissement, 0.0);
}
