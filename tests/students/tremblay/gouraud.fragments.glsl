#version 410

layout (std140) uniform varsUnif
{
    // partie 1: illumination
    int typeIllumination;     // 0:Gouraud, 1:Phong
    bool utiliseSpot;         // indique si on utilise des spots plutôt que des sources ponctuelles
    bool utiliseBlinn;        // indique si on veut utiliser modèle spéculaire de Blinn ou Phong
    bool utiliseDirect;       // indique si on utilise un spot style Direct3D ou OpenGL
    bool afficheNormales;     // indique si on utilise les normales comme couleurs (utile pour le débogage)
    // partie 2: texture
    float tempsGlissement;    // temps de glissement
    int iTexCoul;             // numéro de la texture de couleurs appliquée
    // partie 3b: texture
    int iTexNorm;             // numéro de la texture de normales appliquée
};

uniform sampler2D laTextureCoul;

/////////////////////////////////////////////////////////////////

in Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    // la texture glisse selon s avec le temps
    vec2 texCoord = AttribsIn.texCoord - vec2( tempsGlissement, 0.0 );

    // texel de la texture de couleurs (blanc si aucune texture n'est choisie)
    vec4 couleurTexture = texture( laTextureCoul, texCoord );

    // un texel trop foncé est affiché transparent
    if ( length( couleurTexture.rgb ) < 0.5 ) discard;

    // la couleur interpolée (déjà illuminée aux sommets) est modulée par la texture
    FragColor = AttribsIn.couleur * couleurTexture;

    if ( afficheNormales ) FragColor = AttribsIn.couleur;
}
