// The members of the Attribs block that main.vert passes to main.frag and
// depth.frag, included between the block's braces so that every stage
// declares the same members (a mismatch is a link error). Needs
// NB_LUMIERES (lighting.glsl).
    vec3 pos;                   // camera space
    vec3 normale;               // camera space
    vec3 lumiDir[NB_LUMIERES];  // towards each light, not normalised
    vec3 obsVec;                // towards the eye
    vec2 texCoord;
    vec4 tangente;              // camera space, w = handedness
    vec4 couleur;               // Gouraud, front face
    vec4 couleurDos;            // Gouraud, back face (twoSide)
    // The spots depend on uniforms only: computed once per vertex (as
    // Appendix D.3 does), not once per fragment.
    flat vec3 spotDir[NB_LUMIERES];
    flat vec2 cone;
