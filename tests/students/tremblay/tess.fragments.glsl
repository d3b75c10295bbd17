#version 410

in Attribs {
    float hauteur;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    // la couleur est la hauteur de l'image de base
    float h = AttribsIn.hauteur;
    FragColor = vec4( h, h, h, 1.0 );
}
