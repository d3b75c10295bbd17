#version 410

// Les sommets du patch sont transmis tels quels : les transformations
// sont faites dans le nuanceur d'évaluation.

in vec4 Vertex;
in vec2 TexCoord;

out Attribs {
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    gl_Position = Vertex;
    AttribsOut.texCoord = TexCoord;
}
