#version 410

in float height;
out vec4 FragColor;

void main()
{
    FragColor = vec4(height, height, height, 1.0);
}
