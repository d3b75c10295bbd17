// Axes, spot directions and light markers: positions and colours, no lighting.

uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat4 matrModel;

layout(location = 0) in vec4 Vertex;
layout(location = 3) in vec4 Color;

out vec4 couleur;

void main()
{
    gl_Position = matrProj * matrVisu * matrModel * Vertex;
    couleur = Color;
}
