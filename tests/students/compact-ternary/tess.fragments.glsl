#version 410

in float eH;
out vec4 FragColor;

void main()
{
    FragColor = vec4( vec3( eH ), 1.0 ); // couleur = hauteur
}
