#version 410

// Terrain: coloured by the heightmap's value, as Part 3a asks.

in Attribs {
    float hauteur;
} AttribsIn;

out vec4 FragColor;

void main()
{
    FragColor = vec4(vec3(AttribsIn.hauteur), 1.0);
}
