#version 410

in vec4 Vertex;
in vec4 TexCoord;

out VS_OUT {
    vec2 texCoord;
} vs_out;

void main()
{
    gl_Position = Vertex;           // transformé plus tard (évaluation)
    vs_out.texCoord = TexCoord.st;
}
