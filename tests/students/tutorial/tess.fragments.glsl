#version 410
// Terrain -- fragment stage: the colour is the height read in the image.

uniform sampler2D heightMap;    // texture unit 0

in TerrainVertex {
    vec2 uv;
} fin;

out vec4 FragColor;

void main()
{
    float height = texture(heightMap, fin.uv).r;
    FragColor = vec4(vec3(height), 1.0);
}
