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

in Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main()
{
    // glissement de la texture
    vec2 tc = AttribsIn.texCoord;
    tc.t -= tempsGlissement;

    vec4 texel = texture( laTextureCoul, tc );
    FragColor = AttribsIn.couleur * texel;
}
