#version 410

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D heightmap;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    float h;
} AttribsOut;

void main()
{
    // coins : 0 (-x,-z)  1 (-x,+z)  2 (+x,-z)  3 (+x,+z)
    float u = gl_TessCoord.x;
    float v = gl_TessCoord.y;
    float w0 = (1.0 - u) * (1.0 - v);
    float w1 = (1.0 - u) * v;
    float w2 = u * (1.0 - v);
    float w3 = u * v;

    vec4 p  = w0 * gl_in[0].gl_Position + w1 * gl_in[1].gl_Position
            + w2 * gl_in[2].gl_Position + w3 * gl_in[3].gl_Position;
    vec2 tc = w0 * AttribsIn[0].texCoord + w1 * AttribsIn[1].texCoord
            + w2 * AttribsIn[2].texCoord + w3 * AttribsIn[3].texCoord;

    float h = texture(heightmap, tc).r;
    p.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * p;
    AttribsOut.h = h;
}
