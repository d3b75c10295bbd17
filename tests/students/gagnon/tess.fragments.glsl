#version 410

uniform sampler2D texHauteur;

in Attribs {
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    float h = texture( texHauteur, AttribsIn.texCoord ).r;   // hauteur de l'image de base
    FragColor = vec4( h, h, h, 1.0 );
}
