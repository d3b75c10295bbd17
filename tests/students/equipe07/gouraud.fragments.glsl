#version 410

uniform sampler2D laTextureCoul;

/////////////////////////////////////////////////////////////////

in Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    vec4 couleurTexture = texture( laTextureCoul, AttribsIn.texCoord );

    // texel foncé => transparent
    if ( length( couleurTexture.rgb ) < 0.5 ) discard;

    FragColor = AttribsIn.couleur * couleurTexture;
}
