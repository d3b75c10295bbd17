#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - terrain : nuanceur de sommets (donné)
// Les sommets passent tels quels ; les transformations se font à l'évaluation.

layout(location=0) in vec4 Vertex;
layout(location=8) in vec4 TexCoord;

out VS_OUT
{
    vec2 texCoord;
} vs_out;

void main()
{
    gl_Position = Vertex;
    vs_out.texCoord = TexCoord.st;
}
