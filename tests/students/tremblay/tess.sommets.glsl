#version 410

// Nuanceur de sommets du terrain : il ne fait que passer les coins du patch.
// Les transformations sont faites dans le nuanceur d'évaluation.

layout(location=0) in vec4 Vertex;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    // on garde la position dans le repère de la modélisation
    gl_Position = Vertex;
    AttribsOut.texCoord = TexCoord.st;
}
