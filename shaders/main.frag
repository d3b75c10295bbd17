// Fragment shader of every lit object: Phong lighting, colour and normal
// textures, sliding, dark texels discarded.
//
// A shader that may discard is shaded before its depth test, hidden
// fragments included; so a mesh whose dark texels are discarded is drawn
// twice: depth.frag discards them and writes depth only, then this shader,
// built with JETER_FONCES false, shades the fragments that pass.

#include "lighting.glsl"

#define ATTRIBS in
#include "attribs.glsl"

#ifdef LUEUR_FLAT_INPUTS
#define TEMPS_GLISSEMENT Attribs_divers.z
#endif
#include "texels.glsl"

uniform sampler2D laTextureNorm;
uniform sampler2D laTextureNuit;

layout(location = 0) out vec4 FragColor;
#ifdef LUEUR_AOV
// What the tests compare with the CPU reference: the rasterised inputs.
layout(location = 1) out vec4 aovPosition;  // camera space, w = 1
layout(location = 2) out vec4 aovNormal;    // unit normal before bump, w = facing
layout(location = 3) out vec4 aovTexelNorm; // normal texel, w = 1 if used
layout(location = 4) out vec4 aovTexelCoul; // colour texel, w = 1 if used
layout(location = 5) out vec4 aovTangent;   // camera-space tangent, w = handedness
#endif

// Appendix D.2 (simplified, the default) or tangent-space mapping.
vec3 modifierNormale(vec3 N, vec3 texel)
{
    if (UTILISE_TANGENTES)
    {
        vec3 T = Attribs_tangente.xyz;
        T = normaliserOu(T - N * dot(N, T), perpendiculaire(N));
        vec3 B = cross(N, T) * (Attribs_tangente.w < 0.0 ? -1.0 : 1.0);
        return normaliserOu(mat3(T, B, N) * (texel * 2.0 - 1.0), N);
    }
    vec3 dN = normaliserOu((texel - 0.5) * 2.0, vec3(0.0));
    return normaliserOu(N + dN, N);
}

void main()
{
    vec2 tc = glisser(Attribs_texCoord);

    vec4 texelCoul = vec4(1.0);
    if (ITEXCOUL != 0)
    {
        texelCoul = texture(laTextureCoul, tc);
        if (JETER_FONCES && estFonce(texelCoul))
            discard;
    }

#ifdef LUEUR_FLAT_INPUTS
    Eclairage k = Eclairage(Attribs_fond, Attribs_ambiant, Attribs_diffus, Attribs_speculaire,
                            Attribs_reglages, Attribs_divers.x);
    bool deuxFaces = Attribs_divers.y > 0.5;
#else
    Eclairage k = eclairageDesBlocs();
    bool deuxFaces = LightModel.twoSide;
#endif
    bool dos = deuxFaces && !gl_FrontFacing;
    vec3 N = normaliserOu(Attribs_normale, vec3(0.0, 0.0, 1.0));
    if (dos)
        N = -N;
    vec3 Ngeo = N;

    vec3 texelNorm = vec3(0.5, 0.5, 1.0);
    vec4 coul;
    if (TYPE_ILLUMINATION == 0)
    {
        coul = dos ? Attribs_couleurDos : Attribs_couleur;
    }
    else
    {
        if (ITEXNORM != 0)
        {
            texelNorm = texture(laTextureNorm, tc).rgb;
            N = modifierNormale(N, texelNorm);
        }
        // Towards the eye: -pos, interpolated once (negation commutes
        // with interpolation exactly).
        vec3 O = normaliserOu(-Attribs_pos, vec3(0.0, 0.0, 1.0));
        coul = eclairageAvec(N, O, Attribs_pos, Attribs_lumiPos, Attribs_spotDir, Attribs_cone, k);
    }
    coul *= texelCoul;
    if (ITEXNUIT != 0)
    {
        // The night texture where no light reaches the surface, blended
        // over the terminator (the course's supplementary exercise 7).
        // A light without diffuse (the one of a scene without lights)
        // makes no day.
        float jour = 0.0;
        for (int j = 0; j < NB_LUMIERES; j++)
            if (any(greaterThan(LightSource.diffuse[j].rgb, vec3(0.0))))
                jour = max(jour, dot(N, normaliserOu(Attribs_lumiPos[j] - Attribs_pos, vec3(0.0))));
        coul.rgb = mix(texture(laTextureNuit, tc).rgb, coul.rgb, smoothstep(0.0, 0.3, jour));
    }

    FragColor = AFFICHE_NORMALES ? couleurNormale(N) : coul;
    FragColor = sortie(FragColor);

#ifdef LUEUR_AOV
    aovPosition = vec4(Attribs_pos, 1.0);
    aovNormal = vec4(Ngeo, gl_FrontFacing ? 1.0 : -1.0);
    aovTexelNorm = vec4(texelNorm, ITEXNORM != 0 ? 1.0 : 0.0);
    aovTexelCoul = vec4(texelCoul.rgb, ITEXCOUL != 0 ? 1.0 : 0.0);
    aovTangent = Attribs_tangente;
#endif
}
