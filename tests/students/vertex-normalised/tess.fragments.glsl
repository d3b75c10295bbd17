#version 410

uniform sampler2D heightmap;

in TES_OUT {
    vec2 texCoord;
} fs_in;

out vec4 FragColor;

void main()
{
    // la couleur est la hauteur lue dans l'image (dans [0,1])
    float h = texture( heightmap, fs_in.texCoord ).r;
    FragColor = vec4( h, h, h, 1.0 );
}
