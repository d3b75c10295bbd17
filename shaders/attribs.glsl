// The varyings main.vert passes to main.frag and depth.frag, declared once
// for every stage: the stage that includes this file first defines ATTRIBS
// as `out` (the vertex shader) or `in` (the fragment shaders). They are
// plain variables named Attribs_<member> rather than an interface block,
// since GLSL ES 3.00 (WebGL2) has no blocks between stages; transform
// feedback captures them by these names. Needs NB_LUMIERES (lighting.glsl).
ATTRIBS vec3 Attribs_pos;                   // camera space
ATTRIBS vec3 Attribs_normale;               // camera space
ATTRIBS vec2 Attribs_texCoord;
ATTRIBS vec4 Attribs_tangente;              // camera space, w = handedness
ATTRIBS vec4 Attribs_couleur;               // Gouraud, front face
ATTRIBS vec4 Attribs_couleurDos;            // Gouraud, back face (twoSide)
// The lights and the spots depend on uniforms only: computed once per vertex (as
// Appendix D.3 does), not once per fragment.
flat ATTRIBS vec3 Attribs_lumiPos[NB_LUMIERES]; // camera space
flat ATTRIBS vec3 Attribs_spotDir[NB_LUMIERES];
flat ATTRIBS vec2 Attribs_cone;
#ifdef LUEUR_FLAT_INPUTS
// What the fragment shader's lighting reads from the blocks
// (eclairageDesBlocs()), filled once per vertex.
flat ATTRIBS vec4 Attribs_fond;
flat ATTRIBS vec4 Attribs_ambiant[NB_LUMIERES];
flat ATTRIBS vec4 Attribs_diffus[NB_LUMIERES];
flat ATTRIBS vec4 Attribs_speculaire[NB_LUMIERES];
flat ATTRIBS vec4 Attribs_reglages;
// x: spotExponent, y: twoSide (1 or 0), z: tempsGlissement
flat ATTRIBS vec3 Attribs_divers;
#endif
