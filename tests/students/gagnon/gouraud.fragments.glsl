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

#define GLISSER(tc)      ( (tc) - vec2( tempsGlissement, 0.0 ) )
#define TROP_FONCE(t)    ( length( (t).rgb ) < 0.5 )

in Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    vec4 texel = texture( laTextureCoul, GLISSER( AttribsIn.texCoord ) );
    if ( TROP_FONCE( texel ) ) discard;

    FragColor = texel * clamp( AttribsIn.couleur, 0.0, 1.0 );
}
