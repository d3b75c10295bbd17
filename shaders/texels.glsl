// The colour texture as every lit fragment shader reads it: slid by
// tempsGlissement, and the TP's rule for the dark texels that
// jeterFonces discards, on the texel as stored in both looks; and the
// colour a lit fragment writes (sortie). Needs lighting.glsl (varsUnif)
// first.

uniform sampler2D laTextureCoul;

// The slide offset: varsUnif's, or a flat copy the vertex shader made.
#ifndef TEMPS_GLISSEMENT
#define TEMPS_GLISSEMENT tempsGlissement
#endif

// Subtracting the offset moves the picture towards +s: on the sphere,
// eastwards, so the Earth turns the right way.
vec2 glisser(vec2 st)
{
    return st - vec2(TEMPS_GLISSEMENT, 0.0);
}

#ifdef LUEUR_SRGB
// sRGB-correct lighting: linear light to the value an sRGB buffer stores
// (pow never sees a zero exponent).
vec3 encoderSrgb(vec3 c)
{
    vec3 c0 = clamp(c, 0.0, 1.0);
    return mix(c0 * 12.92, 1.055 * pow(c0, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c0));
}
#endif

// The TP's rule is about the texel as stored; sRGB-correct lighting
// samples it decoded, so it is encoded back first.
bool estFonce(vec4 texel)
{
#ifdef LUEUR_SRGB
    return length(encoderSrgb(texel.rgb)) < 0.5;
#else
    return length(texel.rgb) < 0.5;
#endif
}

// A lit fragment's colour as written: encoded here when the colour buffer
// cannot encode it (LUEUR_ENCODE_SRGB), else as computed.
vec4 sortie(vec4 couleur)
{
#ifdef LUEUR_ENCODE_SRGB
    return vec4(encoderSrgb(couleur.rgb), couleur.a);
#else
    return couleur;
#endif
}
