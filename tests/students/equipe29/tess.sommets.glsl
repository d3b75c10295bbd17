#version 410

layout(location=0) in vec4 Vertex;
layout(location=8) in vec4 TexCoord;

out vec2 tcs_tc;

void main()
{
    gl_Position = Vertex;
    tcs_tc = TexCoord.st;
}
