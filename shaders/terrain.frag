// Terrain colour: the heightmap's value, as the spec asks; or lit (and
// textured) like any other object. The renderer compiles one program per
// choice, with LUEUR_TERRAIN_LIT true or false: on a software rasteriser a
// branch on a uniform runs both sides.

#include "lighting.glsl"
#include "texels.glsl"

#define ATTRIBS in
#include "terrain_attribs.glsl"

layout(location = 0) out vec4 FragColor;

void main()
{
    if (!LUEUR_TERRAIN_LIT)
    {
        FragColor = sortie(vec4(vec3(Attribs_hauteur), 1.0));
        return;
    }
    vec3 N = normaliserOu(Attribs_normale, vec3(0.0, 0.0, 1.0));
    if (LightModel.twoSide && !gl_FrontFacing)
        N = -N;
    vec3 O = normaliserOu(-Attribs_pos, vec3(0.0, 0.0, 1.0));
    vec3 lumiPos[NB_LUMIERES];
    vec3 spotDir[NB_LUMIERES];
    for (int j = 0; j < NB_LUMIERES; j++)
    {
        lumiPos[j] = positionLumiere(j);
        spotDir[j] = UTILISE_SPOT ? directionSpot(j) : vec3(0.0);
    }
    vec4 coul = eclairage(N, O, Attribs_pos, lumiPos, spotDir, UTILISE_SPOT ? cosinusCone() : vec2(0.0));
    if (ITEXCOUL != 0)
    {
        vec4 texel = texture(laTextureCoul, glisser(Attribs_texCoord));
        if (JETER_FONCES && estFonce(texel))
            discard;
        coul *= texel;
    }
    FragColor = sortie(AFFICHE_NORMALES ? couleurNormale(N) : coul);
}
