#version 410

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D heightMap;

in vec2 teUV[];
out float height;

void main()
{
    float u = gl_TessCoord.x, v = gl_TessCoord.y;

    // corners: 0 (-,-)  1 (-,+)  2 (+,-)  3 (+,+)  (x, z)
    vec4 p = mix(mix(gl_in[0].gl_Position, gl_in[2].gl_Position, u),
                 mix(gl_in[1].gl_Position, gl_in[3].gl_Position, u), v);
    vec2 uv = mix(mix(teUV[0], teUV[2], u), mix(teUV[1], teUV[3], u), v);

    height = texture(heightMap, uv).r;
    p.y += 5.0 * height;

    gl_Position = matrProj * matrVisu * matrModel * p;
}
