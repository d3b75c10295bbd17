#version 410
// colour = height of the terrain, read again from the height map

uniform sampler2D heightMap;

in vec2 uvFrag;
out vec4 FragColor;

void main()
{
    float h = texture(heightMap, uvFrag).r;
    FragColor = vec4(h, h, h, 1.0);
}
