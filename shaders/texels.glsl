// The colour texture as every lit fragment shader reads it: slid by
// tempsGlissement, and the TP's rule for the dark texels that
// jeterFonces discards. Needs lighting.glsl (varsUnif) first.

uniform sampler2D laTextureCoul;

// Subtracting the offset moves the picture towards +s: on the sphere,
// eastwards, so the Earth turns the right way.
vec2 glisser(vec2 st)
{
    return st - vec2(tempsGlissement, 0.0);
}

bool estFonce(vec4 texel)
{
    return length(texel.rgb) < 0.5;
}
