#version 410
// terrain: corners go straight through, transforms are done in the evaluation shader

in vec4 Vertex;
in vec4 TexCoord;

out vec2 uvCtrl;

void main()
{
    gl_Position = Vertex;
    uvCtrl = TexCoord.st;
}
