#version 410

layout(vertices = 4) out;

uniform float TessLevelInner, TessLevelOuter;

in vec2 vST[];
out vec2 cST[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    cST[gl_InvocationID] = vST[gl_InvocationID];

    if ( gl_InvocationID == 0 )
    {
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = TessLevelOuter;
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] =
        gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = TessLevelInner;
    }
}
