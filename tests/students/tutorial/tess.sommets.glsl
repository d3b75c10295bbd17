#version 410
// Terrain -- vertex stage: pass-through, the evaluation stage transforms.

layout(location = 0) in vec4 Vertex;
layout(location = 8) in vec4 TexCoord;

out PatchVertex {
    vec2 uv;
} vout;

void main()
{
    gl_Position = Vertex;   // still in model space
    vout.uv = TexCoord.st;
}
