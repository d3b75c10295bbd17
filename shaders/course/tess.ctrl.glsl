#version 410

// Terrain: the tessellation levels come from the uniforms the keys
// i k o l u j change; a level below 1 would discard the patch.

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsOut[];

void main()
{
    AttribsOut[gl_InvocationID].position = AttribsIn[gl_InvocationID].position;
    AttribsOut[gl_InvocationID].texCoord = AttribsIn[gl_InvocationID].texCoord;
    if (gl_InvocationID == 0)
    {
        float interne = max(TessLevelInner, 1.0);
        float externe = max(TessLevelOuter, 1.0);
        gl_TessLevelInner[0] = interne;
        gl_TessLevelInner[1] = interne;
        gl_TessLevelOuter[0] = externe;
        gl_TessLevelOuter[1] = externe;
        gl_TessLevelOuter[2] = externe;
        gl_TessLevelOuter[3] = externe;
    }
}
