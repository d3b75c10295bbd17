#version 410

in Attribs {
    float hauteur;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    FragColor = vec4( vec3( AttribsIn.hauteur ), 1.0 );
}
