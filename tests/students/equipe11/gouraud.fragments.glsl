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

in vec4 vColor;
in vec2 vUV;

out vec4 FragColor;

void main()
{
    vec4 texel = texture(laTextureCoul, vUV);   // white when there is no texture
    if (iTexCoul != 0 && length(texel.rgb) < 0.5) discard;
    FragColor = vColor * texel;
}
