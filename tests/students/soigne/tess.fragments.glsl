#version 410

uniform sampler2D laTexture;   // carte des hauteurs (unité 0)

in Attribs {
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    // la couleur est la hauteur de l'image de base
    float h = texture( laTexture, AttribsIn.texCoord ).r;
    FragColor = vec4( h, h, h, 1.0 );
}
