#version 410

in Attribs {
    float h;
} AttribsIn;

out vec4 FragColor;

void main()
{
    FragColor = vec4(vec3(AttribsIn.h), 1.0);
}
