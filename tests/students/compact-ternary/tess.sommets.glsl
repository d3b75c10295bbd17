#version 410

layout(location = 0) in vec4 Vertex;
layout(location = 8) in vec2 TexCoord;

out vec2 vST;

void main()
{
    gl_Position = Vertex; // les matrices : dans l'évaluation
    vST = TexCoord;
}
