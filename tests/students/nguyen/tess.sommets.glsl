#version 410

in vec4 Vertex;
in vec4 TexCoord;

out Attribs {
    vec2 texCoord;
} AttribsOut;

void main()
{
    gl_Position = Vertex;
    AttribsOut.texCoord = TexCoord.st;
}
