#version 410
// Terrain -- tessellation control: copy the 4 corners, set the levels
// from the two application uniforms.

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in PatchVertex {
    vec2 uv;
} tcin[];

out PatchVertex {
    vec2 uv;
} tcout[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    tcout[gl_InvocationID].uv = tcin[gl_InvocationID].uv;

    if (gl_InvocationID == 0) {
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = TessLevelInner;
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] =
        gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = TessLevelOuter;
    }
}
