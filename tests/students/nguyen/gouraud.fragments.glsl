#version 410

layout(std140) uniform varsUnif {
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
    vec4 speculaire;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main()
{
    vec4 texel = texture(laTextureCoul, AttribsIn.texCoord);
    if (length(texel.rgb) < 0.5)
        discard;

    FragColor = clamp(texel * AttribsIn.couleur + AttribsIn.speculaire, 0.0, 1.0);
}
