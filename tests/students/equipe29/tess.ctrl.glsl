#version 410

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in vec2 tcs_tc[];
out vec2 tes_tc[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    tes_tc[gl_InvocationID] = tcs_tc[gl_InvocationID];

    if (gl_InvocationID == 0)
    {
        gl_TessLevelInner[0] = TessLevelInner;
        gl_TessLevelInner[1] = TessLevelInner;
        gl_TessLevelOuter[0] = TessLevelInner;
        gl_TessLevelOuter[1] = TessLevelInner;
        gl_TessLevelOuter[2] = TessLevelInner;
        gl_TessLevelOuter[3] = TessLevelInner;
    }
}
