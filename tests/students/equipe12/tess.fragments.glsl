#version 410

// La couleur du terrain est la hauteur lue dans l'image, à chaque fragment.

uniform sampler2D textureHauteur;

in Attribs {
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    float h = texture( textureHauteur, AttribsIn.texCoord ).r;
    FragColor = vec4( h, h, h, 1.0 );
}
