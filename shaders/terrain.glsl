// The terrain's surface, for the two stages that place its vertices: the
// evaluation shader of the tessellated patches (terrain.tese) and the
// vertex shader of the grid the renderer subdivides on the CPU where
// there are no tessellation shaders (terrain_grid.vert). A point of the
// flat terrain is lifted by the heightmap, given the normal of the lifted
// surface, and transformed by every matrix. Needs lighting.glsl first.

#define ATTRIBS out
#include "terrain_attribs.glsl"

uniform sampler2D laTextureHauteur;
uniform float hauteurEchelle; // the course uses 5

float hauteurA(vec2 st)
{
    return textureLod(laTextureHauteur, st, 0.0).r;
}

// Places the vertex of the flat terrain at p with texture coordinates st;
// etendue is the world length of one unit of s and of t.
void placerSommet(vec4 p, vec2 st, vec2 etendue)
{
    float h = hauteurA(st);
    p.y += hauteurEchelle * h;

    // Normal from central differences of the heightmap, for lit terrain.
    vec2 texel = 1.0 / vec2(textureSize(laTextureHauteur, 0));
    float dhds = (hauteurA(st + vec2(texel.x, 0.0)) - hauteurA(st - vec2(texel.x, 0.0))) * hauteurEchelle / (2.0 * texel.x * etendue.x);
    float dhdt = (hauteurA(st + vec2(0.0, texel.y)) - hauteurA(st - vec2(0.0, texel.y))) * hauteurEchelle / (2.0 * texel.y * etendue.y);
    // s runs along +x, t along -z.
    vec3 n = normaliserOu(vec3(-dhds, 1.0, dhdt), vec3(0.0, 1.0, 0.0));

    vec4 posVisu = matrVisu * matrModel * p;
    gl_Position = matrProj * posVisu;
    Attribs_pos = posVisu.xyz;
    Attribs_normale = matrNormale * n;
    Attribs_texCoord = st;
    Attribs_hauteur = h;
}
