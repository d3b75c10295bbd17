#version 410

// ----- Terrain : la couleur est la hauteur lue dans l'image -----

uniform sampler2D laHauteur;

in  vec2 eCoordTex;
out vec4 FragColor;

void main( void )
{
    float h = texture( laHauteur, eCoordTex ).r;
    FragColor = vec4( h, h, h, 1.0 );
}
