#version 410

uniform sampler2D laTextureCoul;

layout (std140) uniform varsUnif
{
    // partie 1: illumination
    int typeIllumination;     // 0:Gouraud, 1:Phong
    bool utiliseSpot;         // indique si on utilise un spot ou une source ponctuelle
    bool utiliseBlinn;        // indique si on veut utiliser modèle spéculaire de Blinn ou Phong
    bool utiliseDirect;       // indique si on utilise un spot style Direct3D ou OpenGL
    bool afficheNormales;     // indique si on utilise les normales comme couleurs (utile pour le débogage)
    // partie 2: texture
    float tempsGlissement;    // temps de glissement
    int iTexCoul;             // numéro de la texture de couleurs appliquée
    // partie 3b: texture
    int iTexNorm;             // numéro de la texture de normales appliquée
};

/////////////////////////////////////////////////////////////////

in Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    vec4 couleurTexture = texture( laTextureCoul, AttribsIn.texCoord );

    // les texels foncés sont transparents
    if ( length( couleurTexture.rgb ) < 0.5 ) discard;

    // la couleur interpolée est modulée par la texture
    FragColor = clamp( AttribsIn.couleur * couleurTexture, 0.0, 1.0 );
}
