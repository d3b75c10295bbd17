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

in VS_OUT {
    vec4 couleurAD;
    vec4 couleurS;
    vec2 texCoord;
} fs_in;

out vec4 FragColor;

void main()
{
    // glissement en s : moins le temps => vers l'est
    vec4 texel = texture( laTextureCoul, fs_in.texCoord - vec2( tempsGlissement, 0.0 ) );
    if ( length( texel.rgb ) < 0.5 ) discard; // texel foncé => transparent

    // la texture module ambiante + diffuse, la spéculaire reste blanche
    vec4 couleur = texel * clamp( fs_in.couleurAD, 0.0, 1.0 ) + fs_in.couleurS;
    FragColor = clamp( couleur, 0.0, 1.0 );
}
