#version 410
// Terrain -- tessellation evaluation: bilinear patch, displaced by the
// heightmap, then transformed (model -> view -> clip).

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D heightMap;    // texture unit 0

const float HEIGHT_SCALE = 5.0;

in PatchVertex {
    vec2 uv;
} tein[];

out TerrainVertex {
    vec2 uv;
} teout;

// Corners arrive in triangle-strip order:
//   0 = (-h, -h)   1 = (-h, +h)   2 = (+h, -h)   3 = (+h, +h)   (x, z)
// gl_TessCoord.x goes from corner 0 towards corner 1 (along z),
// gl_TessCoord.y from corner 0 towards corner 2 (along x).
vec4 bilerp(vec4 c0, vec4 c1, vec4 c2, vec4 c3, vec2 t)
{
    return mix(mix(c0, c1, t.x), mix(c2, c3, t.x), t.y);
}
vec2 bilerp(vec2 c0, vec2 c1, vec2 c2, vec2 c3, vec2 t)
{
    return mix(mix(c0, c1, t.x), mix(c2, c3, t.x), t.y);
}

void main()
{
    vec2 t = gl_TessCoord.xy;
    vec4 p  = bilerp(gl_in[0].gl_Position, gl_in[1].gl_Position,
                     gl_in[2].gl_Position, gl_in[3].gl_Position, t);
    vec2 uv = bilerp(tein[0].uv, tein[1].uv, tein[2].uv, tein[3].uv, t);

    float height = texture(heightMap, uv).r;   // grey image: r == g == b
    p.y += HEIGHT_SCALE * height;

    teout.uv = uv;
    gl_Position = matrProj * matrVisu * matrModel * p;
}
