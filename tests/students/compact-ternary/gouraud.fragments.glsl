#version 410

layout(std140) uniform varsUnif {
    int typeIllumination;
    bool utiliseSpot, utiliseBlinn, utiliseDirect, afficheNormales;
    float tempsGlissement;
    int iTexCoul, iTexNorm;
};

uniform sampler2D laTextureCoul;

in vec4 vCoul;
in vec2 vST;

out vec4 FragColor;

void main()
{
    vec4 tx = texture( laTextureCoul, vST - vec2( tempsGlissement, 0.0 ) ); // glisse vers l'est
    if ( length( tx.rgb ) < 0.5 ) discard;                                   // foncé => transparent
    FragColor = clamp( vCoul, 0.0, 1.0 ) * tx;
}
