#version 450 core
// Terrain colour: the heightmap's value, as the spec asks; or lit (and
// textured) like any other object when `eclaireTerrain` is on.

#include "lighting.glsl"

layout(binding = 0) uniform sampler2D laTextureCoul;
// The renderer compiles one program per choice (ECLAIRE_TERRAIN true or
// false): on a software rasteriser a branch on a uniform runs both sides.
#ifndef ECLAIRE_TERRAIN
uniform bool eclaireTerrain;
#define ECLAIRE_TERRAIN eclaireTerrain
#endif

in Attribs {
    vec3 pos;
    vec3 normale;
    vec2 texCoord;
    float hauteur;
} AttribsIn;

layout(location = 0) out vec4 FragColor;

void main()
{
    if (!ECLAIRE_TERRAIN)
    {
        FragColor = vec4(vec3(AttribsIn.hauteur), 1.0);
        return;
    }
    vec3 N = normaliserOu(AttribsIn.normale, vec3(0.0, 0.0, 1.0));
    if (!gl_FrontFacing)
        N = -N;
    vec3 O = normaliserOu(-AttribsIn.pos, vec3(0.0, 0.0, 1.0));
    vec3 lumiDir[NB_LUMIERES];
    vec3 spotDir[NB_LUMIERES];
    for (int j = 0; j < NB_LUMIERES; j++)
    {
        lumiDir[j] = (matrVisu * LightSource.position[j]).xyz - AttribsIn.pos;
        spotDir[j] = UTILISE_SPOT ? directionSpot(j) : vec3(0.0);
    }
    vec4 coul = eclairage(N, O, lumiDir, spotDir, UTILISE_SPOT ? cosinusCone() : vec2(0.0));
    if (ITEXCOUL != 0)
    {
        vec4 texel = texture(laTextureCoul, AttribsIn.texCoord - vec2(tempsGlissement, 0.0));
        if (length(texel.rgb) < 0.5)
            discard;
        coul *= texel;
    }
    FragColor = AFFICHE_NORMALES ? vec4(0.5 + 0.5 * N, 1.0) : coul;
}
