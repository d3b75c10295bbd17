#version 410

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in vec2 tcUV[];
out vec2 teUV[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    teUV[gl_InvocationID] = tcUV[gl_InvocationID];

    if (gl_InvocationID == 0) {
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = TessLevelInner;
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] =
        gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = TessLevelOuter;
    }
}
