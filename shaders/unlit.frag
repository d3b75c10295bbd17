// Axes, spot directions and light markers.

in vec4 couleur;
layout(location = 0) out vec4 FragColor;

void main()
{
    FragColor = couleur;
}
