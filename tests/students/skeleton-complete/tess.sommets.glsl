#version 410

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

layout(location=0) in vec4 Vertex;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    // les transformations sont faites dans le nuanceur d'évaluation
    gl_Position = Vertex;
    AttribsOut.texCoord = TexCoord.st;
}
