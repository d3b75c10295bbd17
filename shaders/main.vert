// Vertex shader of every lit object. Gouraud lights here; Phong passes
// the camera-space vectors on to the fragment shader.

#include "lighting.glsl"

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec4 TexCoord;
layout(location = 9) in vec4 Tangent; // xyz, w = handedness

// The depth pass (depth.frag) and the shading pass (main.frag) of a mesh
// with discarded texels must put every fragment at the same depth.
invariant gl_Position;

#define ATTRIBS out
#include "attribs.glsl"

void main()
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;

    Attribs_pos = pos;
    Attribs_normale = matrNormale * Normal;
    for (int j = 0; j < NB_LUMIERES; j++)
        Attribs_lumiPos[j] = positionLumiere(j);
    Attribs_texCoord = TexCoord.st;
    Attribs_tangente = vec4(mat3(matrVisu * matrModel) * Tangent.xyz, Tangent.w);
    for (int j = 0; j < NB_LUMIERES; j++)
        Attribs_spotDir[j] = UTILISE_SPOT ? directionSpot(j) : vec3(0.0);
    Attribs_cone = UTILISE_SPOT ? cosinusCone() : vec2(0.0);
#ifdef LUEUR_FLAT_INPUTS
    Eclairage k = eclairageDesBlocs();
    Attribs_fond = k.fond;
    Attribs_ambiant = k.ambiant;
    Attribs_diffus = k.diffus;
    Attribs_speculaire = k.speculaire;
    Attribs_reglages = k.reglages;
    Attribs_divers = vec3(k.exposantSpot, LightModel.twoSide ? 1.0 : 0.0, tempsGlissement);
#endif

    if (TYPE_ILLUMINATION == 0)
    {
        vec3 N = normaliserOu(Attribs_normale, vec3(0.0, 0.0, 1.0));
        vec3 O = normaliserOu(-pos, vec3(0.0, 0.0, 1.0));
        Attribs_couleur = eclairage(N, O, pos, Attribs_lumiPos, Attribs_spotDir, Attribs_cone);
        Attribs_couleurDos = LightModel.twoSide
            ? eclairage(-N, O, pos, Attribs_lumiPos, Attribs_spotDir, Attribs_cone)
            : Attribs_couleur;
    }
    else
    {
        Attribs_couleur = vec4(1.0);
        Attribs_couleurDos = vec4(1.0);
    }
}
