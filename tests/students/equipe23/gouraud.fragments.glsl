#version 410

layout (std140) uniform varsUnif
{
    int typeIllumination;
    bool utiliseBlinn;
    bool utiliseSpot;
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

void main( void )
{
    FragColor = AttribsIn.couleur;

    if ( iTexCoul != 0 )
    {
        vec4 texel = texture( laTextureCoul, AttribsIn.texCoord );
        if ( length( texel ) < 0.5 ) discard;   // texels foncés transparents
        FragColor = texel;
    }
}
