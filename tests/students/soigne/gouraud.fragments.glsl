#version 410

// INF2705 TP3 -- Gouraud : la couleur arrive déjà calculée aux sommets.

uniform sampler2D laTextureCoul;

in Attribs {
    vec4 couleurAD;
    vec4 couleurS;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    vec4 texel = texture( laTextureCoul, AttribsIn.texCoord );

    // un texel foncé est affiché transparent
    if ( length( texel.rgb ) < 0.5 ) discard;

    // la texture module l'ambiante et la diffuse ; la spéculaire reste blanche par-dessus
    FragColor = clamp( texel * AttribsIn.couleurAD + AttribsIn.couleurS, 0.0, 1.0 );
}
