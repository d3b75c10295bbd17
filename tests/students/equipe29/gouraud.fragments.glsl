#version 410

layout (std140) uniform varsUnif
{
    int typeIllumination;
    bool utiliseSpot;
    bool utiliseBlinn;
    bool utiliseDirect;
    bool afficheNormales;
    float tempsGlissement;
    int iTexCoul;
    int iTexNorm;
};

uniform sampler2D laTextureCoul;

in vec4 couleur;
in vec2 tc;

out vec4 FragColor;

void main()
{
    FragColor = couleur;
    if (iTexCoul > 0)
        FragColor *= texture(laTextureCoul, tc);
}
