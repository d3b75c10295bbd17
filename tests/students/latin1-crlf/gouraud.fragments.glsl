#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - nuanceur de fragments de Gouraud
// La couleur arrive déjà calculée ; on la sature puis on la module par la texture.

uniform sampler2D laTextureCoul;

in VS_OUT
{
    vec4 couleur;
    vec2 texCoord;
} fs_in;

out vec4 FragColor;

void main()
{
    vec4 texel = texture( laTextureCoul, fs_in.texCoord );

    // texel foncé => fragment transparent (on le jette)
    if ( ( texel.r + texel.g + texel.b ) / 3.0 < 0.5 )
        discard;

    FragColor = clamp( fs_in.couleur, 0.0, 1.0 ) * texel;
}
