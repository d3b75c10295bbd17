// The terrain where there are no tessellation shaders (WebGL2, or the
// grid option of a desktop context): the renderer subdivides the patches
// on the CPU at the inner and outer levels the tessellator would use, and
// this shader lifts each vertex of that grid as terrain.tese lifts the
// tessellator's (terrain.glsl).

#include "lighting.glsl"
#include "terrain.glsl"

layout(location = 0) in vec4 Vertex;
layout(location = 8) in vec4 TexCoord;

uniform vec2 etendueTerrain; // world length of one unit of s and of t

void main()
{
    placerSommet(Vertex, TexCoord.st, etendueTerrain);
}
