// Terrain evaluation: bilinear interpolation of the patch's corners and
// texture coordinates, then the height from the heightmap and every
// matrix transform (terrain.glsl; the vertex shader does none).

#include "lighting.glsl"
#include "terrain.glsl"

layout(quads, equal_spacing, ccw) in;

in Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsIn[];

void main()
{
    vec2 uv = gl_TessCoord.xy;
    // Corners: 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1).
    vec4 p = mix(mix(AttribsIn[0].position, AttribsIn[1].position, uv.x),
                 mix(AttribsIn[3].position, AttribsIn[2].position, uv.x), uv.y);
    vec2 st = mix(mix(AttribsIn[0].texCoord, AttribsIn[1].texCoord, uv.x),
                  mix(AttribsIn[3].texCoord, AttribsIn[2].texCoord, uv.x), uv.y);
    vec3 a = AttribsIn[0].position.xyz, b = AttribsIn[1].position.xyz, d = AttribsIn[3].position.xyz;
    vec2 etendue = vec2(length(b - a), length(d - a)) / max(abs(AttribsIn[2].texCoord - AttribsIn[0].texCoord), vec2(1e-6));
    placerSommet(p, st, etendue);
}
