#version 410

// Nuanceur de sommets du modèle d'illumination de Phong.
// On ne fait ici que préparer ce dont le nuanceur de fragments a besoin :
// la position et la normale dans le repère de la caméra et les coordonnées
// de texture. Tous les vecteurs L, O et D sont calculés par fragment.

layout(std140) uniform varsUnif
{
    int typeIllumination;     // 0:Gouraud, 1:Phong
    bool utiliseBlinn;        // modèle spéculaire de Blinn ou de Phong
    bool utiliseSpot;         // sources ponctuelles ou spots
    bool utiliseDirect;       // spot style Direct3D ou OpenGL
    bool afficheNormales;     // normales comme couleurs (débogage)
    float tempsGlissement;    // décalage de la texture selon le temps
    int iTexCoul;             // numéro de la texture de couleurs
    int iTexNorm;             // numéro de la texture de normales
};

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec3 posCam;    // position du point dans le repère de la caméra
    vec3 normale;   // normale dans le repère de la caméra (non unitaire)
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    vec4 posCam = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCam;

    AttribsOut.posCam = posCam.xyz;
    AttribsOut.normale = matrNormale * Normal;

    // glissement selon s seulement (la Terre tourne vers l'est)
    AttribsOut.texCoord = TexCoord.st + vec2( -tempsGlissement, 0.0 );
}
