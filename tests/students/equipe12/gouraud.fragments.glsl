#version 410

// Nuanceur de fragments de Gouraud : la couleur interpolée, modulée par la texture.

uniform sampler2D laTextureCoul;

in Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    vec4 texel = texture( laTextureCoul, AttribsIn.texCoord );
    if ( length( texel.rgb ) < 0.5 ) discard;   // texel foncé : transparent

    FragColor = AttribsIn.couleur * texel;
}
