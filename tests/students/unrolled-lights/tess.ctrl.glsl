#version 410
layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in vec2 uvCtrl[];
out vec2 uvEval[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    uvEval[gl_InvocationID] = uvCtrl[gl_InvocationID];

    gl_TessLevelOuter[0] = TessLevelOuter;
    gl_TessLevelOuter[1] = TessLevelOuter;
    gl_TessLevelOuter[2] = TessLevelOuter;
    gl_TessLevelOuter[3] = TessLevelOuter;
    gl_TessLevelInner[0] = TessLevelInner;
    gl_TessLevelInner[1] = TessLevelInner;
}
