#version 410

// Terrain: the patch's corners pass through untransformed; the
// evaluation shader does every matrix transform (Part 3a).

layout(location = 0) in vec4 Vertex;
layout(location = 8) in vec4 TexCoord;

out Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsOut;

void main()
{
    AttribsOut.position = Vertex;
    AttribsOut.texCoord = TexCoord.st;
}
