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
    // la couleur de la texture (blanche si aucune texture)
    vec4 coulTex = texture( laTextureCoul, AttribsIn.texCoord );
    // un texel foncé est plutôt transparent
    if ( length( coulTex.rgb ) < 0.5 ) discard;

    // la couleur interpolée est modulée par la texture
    FragColor = AttribsIn.couleur * coulTex;
}
