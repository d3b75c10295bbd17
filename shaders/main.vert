#version 450 core
// Vertex shader of every lit object. Gouraud lights here; Phong passes
// the camera-space vectors on to the fragment shader.

#include "lighting.glsl"

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec4 TexCoord;
layout(location = 9) in vec4 Tangent; // xyz, w = handedness

out Attribs {
    vec3 pos;                   // camera space
    vec3 normale;               // camera space
    vec3 lumiDir[NB_LUMIERES];  // towards each light, not normalised
    vec3 obsVec;                // towards the eye
    vec2 texCoord;
    vec4 tangente;              // camera space, w = handedness
    vec4 couleur;               // Gouraud, front face
    vec4 couleurDos;            // Gouraud, back face (twoSide)
} AttribsOut;

void main()
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;

    AttribsOut.pos = pos;
    AttribsOut.normale = matrNormale * Normal;
    AttribsOut.obsVec = -pos;
    for (int j = 0; j < NB_LUMIERES; j++)
        AttribsOut.lumiDir[j] = (matrVisu * LightSource.position[j]).xyz - pos;
    AttribsOut.texCoord = TexCoord.st;
    AttribsOut.tangente = vec4(mat3(matrVisu * matrModel) * Tangent.xyz, Tangent.w);

    if (TYPE_ILLUMINATION == 0)
    {
        vec3 N = normaliserOu(AttribsOut.normale, vec3(0.0, 0.0, 1.0));
        vec3 O = normaliserOu(-pos, vec3(0.0, 0.0, 1.0));
        AttribsOut.couleur = eclairage(N, O, AttribsOut.lumiDir);
        AttribsOut.couleurDos = LightModel.twoSide ? eclairage(-N, O, AttribsOut.lumiDir)
                                                   : AttribsOut.couleur;
    }
    else
    {
        AttribsOut.couleur = vec4(1.0);
        AttribsOut.couleurDos = vec4(1.0);
    }
}
