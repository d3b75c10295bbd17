#version 410

layout(location = 0) in vec4 Vertex;
layout(location = 8) in vec4 TexCoord;

out vec2 tcUV;

void main()
{
    gl_Position = Vertex;     // transformed later, in the evaluation shader
    tcUV = TexCoord.st;
}
