#version 410

in Attribs {
    float hauteur;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    FragColor = vec4( AttribsIn.hauteur, AttribsIn.hauteur, AttribsIn.hauteur, 1.0 );
}
