// The varyings of the terrain's surface, from the stage that places its
// vertices (terrain.tese, or terrain_grid.vert without tessellation) to
// terrain.frag, declared once: the including file defines ATTRIBS as
// `out` or `in` first. Plain variables, as in attribs.glsl (GLSL ES 3.00
// has no blocks between stages); transform feedback captures them by
// these names.
ATTRIBS vec3 Attribs_pos;      // camera space
ATTRIBS vec3 Attribs_normale;  // camera space
ATTRIBS vec2 Attribs_texCoord;
ATTRIBS float Attribs_hauteur; // the heightmap's value, in [0, 1]
