#version 410

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec2 texCoord;
} AttribsOut[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    AttribsOut[gl_InvocationID].texCoord = AttribsIn[gl_InvocationID].texCoord;

    gl_TessLevelInner[0] = TessLevelInner;
    gl_TessLevelInner[1] = TessLevelInner;
    for (int i = 0; i < 4; i++)
        gl_TessLevelOuter[i] = TessLevelOuter;
}
