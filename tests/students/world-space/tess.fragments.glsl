#version 410

/* La couleur du terrain est sa hauteur dans l'image de base. */

in  float hauteur;
out vec4  FragColor;

void main()
{
    FragColor = vec4( vec3( hauteur ), 1.0 );
}
