#version 410

in Attribs {
    vec4 couleur;
} AttribsIn;

out vec4 FragColor;

void main()
{
    FragColor = AttribsIn.couleur;
}
