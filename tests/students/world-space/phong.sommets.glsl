#version 410

/*
 * Note : je fais tout l'eclairage dans le repere du MONDE (pas celui de la camera).
 * Les lumieres sont deja donnees dans le monde, il suffit d'y amener le point,
 * la normale et l'oeil. Le resultat est le meme car la visualisation est une
 * transformation rigide (rotation + translation), qui conserve les angles.
 */

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec2 TexCoord;

out vec3 posMonde;
out vec3 normaleMonde;
out vec2 coordTex;

layout (std140) uniform varsUnif
{
    int   typeIllumination;
    bool  utiliseBlinn;
    bool  utiliseSpot;
    bool  utiliseDirect;
    bool  afficheNormales;
    float tempsGlissement;
    int   iTexCoul;
    int   iTexNorm;
};

void main()
{
    vec4 p = matrModel * Vertex;
    gl_Position = matrProj * matrVisu * p;

    posMonde = p.xyz;
    normaleMonde = transpose( inverse( mat3( matrModel ) ) ) * Normal;  /* normalisee dans le nuanceur de fragments */

    /* glissement vers l'est : on recule la coordonnee s */
    coordTex = vec2( TexCoord.x - tempsGlissement, TexCoord.y );
}
