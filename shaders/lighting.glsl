// The four uniform blocks of the spec and the lighting shared by the
// vertex shader (Gouraud) and the fragment shader (Phong). All lighting
// happens in camera space (Appendix D). The CPU reference of every
// function here is crates/lueur-shading/src/lib.rs; keep them in step.
//
// No shader file has a #version line: lueur writes `#version 410 core`
// (OpenGL 4.1, macOS's newest) before the defines. GLSL 4.10 has no
// layout(binding): the renderer binds each block and sampler by its name
// after linking (crates/lueur-gl/src/renderer/program.rs).

#ifndef NB_LUMIERES
#define NB_LUMIERES 3
#endif

layout(std140) uniform LightSourceParameters
{
    vec4 ambient[NB_LUMIERES];
    vec4 diffuse[NB_LUMIERES];
    vec4 specular[NB_LUMIERES];
    vec4 position[NB_LUMIERES];      // world space
    vec3 spotDirection[NB_LUMIERES]; // world space, from the light outwards
    float spotExponent;
    float spotAngleOuverture;        // degrees, [0, 90]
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
    int typeIllumination;   // 0: Gouraud, 1: Phong
    bool utiliseBlinn;      // Blinn rather than Phong specular
    bool utiliseSpot;       // spots rather than point lights
    bool utiliseDirect;     // Direct3D rather than OpenGL spot
    bool afficheNormales;   // normals as colours (debugging)
    float tempsGlissement;  // texture slide offset, in [0, 1)
    int iTexCoul;           // colour texture, 0 = none
    int iTexNorm;           // normal texture, 0 = none
    bool utiliseTangentes;  // tangent-space rather than simplified bump
    float TessLevelInner;
    float TessLevelOuter;
    int iTexNuit;           // night texture, shown where unlit, 0 = none
    bool jeterFonces;       // discard dark colour texels (the TP's rule)
};

// The switches of varsUnif are read through macros (UTILISE_BLINN for
// utiliseBlinn, ...), which the program builder defines before this file:
// as the uniform itself in the spec's program, switchable at run time, or
// as a constant in a specialised one, whose unused branches the compiler
// drops. The table of them is crates/lueur-gl/src/renderer/features.rs.

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

// A vector shorter than 1e-6 counts as zero.
const float LUEUR_ZERO = 1e-6;
// The narrowest Direct3D soft edge; narrower is a hard step, since
// smoothstep with equal edges is undefined.
const float LUEUR_MIN_EDGE = 1e-6;
// The band of N.L above 0 over which a light's specular term fades in: a
// light in the plane of a face has N.L = 0 give or take rounding, and a
// term that switched on at N.L > 0 would flip from pixel to pixel.
const float LUEUR_GRAZING = 0.02;

// Lengths are taken on u = v / m, m its largest component: the squared
// length of a vector 1e20 long overflows a float, |u|^2 in [1, 3] cannot.
// One reciprocal and one inverse square root per vector and no other
// division: on a software rasteriser a division costs several products.
// xyz: the unit vector v / |v|, or zero when |v| <= 1e-6; w: |v|.
vec4 directionLongueur(vec3 v)
{
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    // A zero (or denormal) v keeps u finite: its length is then below 1e-6.
    vec3 u = v * (1.0 / max(m, 1e-30));
    float u2 = dot(u, u);
    float inv = inversesqrt(max(u2, 1.0));
    float d = m * (u2 * inv);
    return vec4(d > LUEUR_ZERO ? u * inv : vec3(0.0), d);
}

float longueur(vec3 v)
{
    return directionLongueur(v).w;
}

vec3 normaliserOu(vec3 v, vec3 secours)
{
    vec4 r = directionLongueur(v);
    return r.w > LUEUR_ZERO ? r.xyz : secours;
}

vec3 perpendiculaire(vec3 n)
{
    vec3 aide = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    return normaliserOu(cross(n, aide), vec3(0.0, 0.0, 1.0));
}

// The cone of Appendix D.3, the same for every light: x = cos(delta),
// clamped to [0, 1] (cos(radians(90)) is -4e-8 in float, and pow of a
// negative base is undefined), y = cos(theta_outer) = cos(delta)^(1.01 + c/2).
vec2 cosinusCone()
{
    float cosDelta = max(cos(radians(LightSource.spotAngleOuverture)), 0.0);
    float c = max(LightSource.spotExponent, 0.0);
    float cosOuter = cosDelta > 0.0 ? pow(cosDelta, 1.01 + c / 2.0) : 0.0;
    return vec2(cosDelta, cosOuter);
}

float facteurSpot(float cosGamma, vec2 cone, float exposant)
{
    if (UTILISE_DIRECT)
    {
        if (cone.x - cone.y < LUEUR_MIN_EDGE)
            return cosGamma > cone.x ? 1.0 : 0.0;
        return smoothstep(cone.y, cone.x, cosGamma);
    }
    // Inside the cone cosGamma > cos(delta) >= 0, so pow sees a positive base.
    return cosGamma > cone.x ? pow(cosGamma, max(exposant, 0.0)) : 0.0;
}

// Never above 1: a light touching the surface cannot amplify to infinity.
// k: the constant, linear and quadratic attenuation.
float attenuation(float d, vec3 k)
{
    return 1.0 / max(k.x + k.y * d + k.z * d * d, 1.0);
}

// What the lighting reads from the blocks, read once: the products of
// the material's and each light's colours, and the scalars. A fragment
// shader can take it from flat inputs the vertex shader filled
// (LUEUR_FLAT_INPUTS): llvmpipe reads a block member in a fragment shader lane
// by lane, with a bounds check for each, where a flat input is one load.
struct Eclairage
{
    vec4 fond;                   // emission + ambient * LightModel.ambient
    vec4 ambiant[NB_LUMIERES];   // FrontMaterial.ambient * LightSource.ambient[j]
    vec4 diffus[NB_LUMIERES];    // FrontMaterial.diffuse * LightSource.diffuse[j]
    vec4 speculaire[NB_LUMIERES]; // FrontMaterial.specular * LightSource.specular[j]
    // shininess, constant, linear and quadratic attenuation
    vec4 reglages;
    float exposantSpot;
};

Eclairage eclairageDesBlocs()
{
    Eclairage k;
    k.fond = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for (int j = 0; j < NB_LUMIERES; j++)
    {
        k.ambiant[j] = FrontMaterial.ambient * LightSource.ambient[j];
        k.diffus[j] = FrontMaterial.diffuse * LightSource.diffuse[j];
        k.speculaire[j] = FrontMaterial.specular * LightSource.specular[j];
    }
    k.reglages = vec4(FrontMaterial.shininess, LightSource.constantAttenuation,
                      LightSource.linearAttenuation, LightSource.quadraticAttenuation);
    k.exposantSpot = LightSource.spotExponent;
    return k;
}

// The camera-space direction of light j's spot, towards the light
// (Appendix D.3), for the vertex shader to pass on: it depends on
// uniforms only.
vec3 directionSpot(int j)
{
    return normaliserOu(mat3(matrVisu) * -LightSource.spotDirection[j], vec3(0.0));
}

// Light j's contribution; lumiDir points from the surface to the light
// (not normalised), N and O are unit vectors, NdotO = dot(N, O), D is
// directionSpot(j), cone is cosinusCone() and k what the blocks hold.
vec4 calculerReflexion(int j, vec3 lumiDir, vec3 N, vec3 O, float NdotO, vec3 D, vec2 cone, Eclairage k)
{
    // One length for both the direction and the attenuation; a light
    // closer than 1e-6 gives no direction.
    vec4 Ld = directionLongueur(lumiDir);
    vec3 L = Ld.xyz;
    float d = Ld.w;
    vec4 coul = k.ambiant[j];
    float NdotL = dot(N, L);
    coul += k.diffus[j] * max(NdotL, 0.0);
    // Blinn: N.H with H = (L + O) / |L + O| (|L + O| <= 2, no overflow;
    // H = N where L + O vanishes). Phong: reflect(-L, N).O expanded, so
    // that N.O is shared by every light.
    vec3 H = L + O;
    float h2 = dot(H, H);
    float s = UTILISE_BLINN ? (h2 > LUEUR_ZERO * LUEUR_ZERO ? (NdotL + NdotO) * inversesqrt(h2) : 1.0)
                            : 2.0 * NdotL * NdotO - dot(L, O);
    // s > 0 keeps pow away from pow(0, 0) and negative bases; the specular
    // term fades in with N.L, so it is continuous at grazing incidence.
    if (s > 0.0)
        coul += k.speculaire[j]
                * (pow(s, max(k.reglages.x, 0.0))
                   * smoothstep(0.0, LUEUR_GRAZING, NdotL));
    float spot = UTILISE_SPOT ? facteurSpot(dot(L, D), cone, k.exposantSpot) : 1.0;
    return coul * (spot * attenuation(d, k.reglages.yzw));
}

// The camera-space position of light j (it depends on uniforms only).
vec3 positionLumiere(int j)
{
    return (matrVisu * LightSource.position[j]).xyz;
}

// The lit colour at camera-space pos; lumiPos[j] = positionLumiere(j),
// spotDir[j] = directionSpot(j), cone = cosinusCone(), k what the blocks
// hold (eclairageDesBlocs()).
vec4 eclairageAvec(vec3 N, vec3 O, vec3 pos, vec3 lumiPos[NB_LUMIERES], vec3 spotDir[NB_LUMIERES], vec2 cone, Eclairage k)
{
    vec4 coul = k.fond;
    float NdotO = dot(N, O);
    for (int j = 0; j < NB_LUMIERES; j++)
        coul += calculerReflexion(j, lumiPos[j] - pos, N, O, NdotO, spotDir[j], cone, k);
    return clamp(coul, 0.0, 1.0);
}

// The same with the blocks read here.
vec4 eclairage(vec3 N, vec3 O, vec3 pos, vec3 lumiPos[NB_LUMIERES], vec3 spotDir[NB_LUMIERES], vec2 cone)
{
    return eclairageAvec(N, O, pos, lumiPos, spotDir, cone, eclairageDesBlocs());
}

// The colour that shows a unit normal (afficheNormales, for debugging).
vec4 couleurNormale(vec3 N)
{
    return vec4(0.5 + 0.5 * N, 1.0);
}
