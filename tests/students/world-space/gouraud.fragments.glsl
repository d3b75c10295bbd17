#version 410

/* Gouraud : la couleur est deja calculee aux sommets, on applique la texture. */

uniform sampler2D laTextureCoul;

in vec4 couleurSommet;
in vec2 coordTex;

out vec4 FragColor;

void main()
{
    vec4 texel = texture( laTextureCoul, coordTex );
    if ( length( texel.rgb ) < 0.5 ) discard;   /* texel fonce : transparent */
    FragColor = couleurSommet * texel;
}
