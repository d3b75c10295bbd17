#version 410

in float h;
out vec4 FragColor;

void main()
{
    FragColor = vec4(h, h, h, 1.0);
}
