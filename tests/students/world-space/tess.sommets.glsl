#version 410

/* Terrain : les coins du patch passent tels quels, tout se fait dans l'evaluation. */

layout(location = 0) in vec4 Vertex;
layout(location = 8) in vec2 TexCoord;

out vec2 tcSommet;

void main()
{
    gl_Position = Vertex;
    tcSommet = TexCoord;
}
