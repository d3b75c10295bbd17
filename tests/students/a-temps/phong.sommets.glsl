#version 410

// Définition des paramètres des sources de lumière
layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];      // dans le repère du monde
    vec3 spotDirection[3]; // dans le repère du monde
    float spotExponent;
    float spotAngleOuverture; // ([0.0,90.0] ou 180.0)
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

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

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

/////////////////////////////////////////////////////////////////

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec3 normale, obsVec;
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    // transformation standard du sommet
    gl_Position = matrProj * matrVisu * matrModel * Vertex;

    // calculer la position du sommet dans le repère de la caméra
    vec3 pos = ( matrVisu * matrModel * Vertex ).xyz;

    // calculer la normale qui sera interpolée pour le nuanceur de fragments
    AttribsOut.normale = matrNormale * Normal;

    // calculer le vecteur de la direction vers l'observateur
    AttribsOut.obsVec = ( -pos ); // =(0-pos)

    for ( int j = 0 ; j < 3 ; ++j )
    {
        // vecteur de la direction de la lumière
        AttribsOut.lumiDir[j] = ( matrVisu * LightSource.position[j] ).xyz - pos;
        // direction du spot dans le repère de la caméra
        AttribsOut.spotDir[j] = mat3( matrVisu ) * -LightSource.spotDirection[j];
    }

    // la texture glisse selon s (vers l'est sur la sphère)
    AttribsOut.texCoord = TexCoord.st - vec2( tempsGlissement, 0.0 );
}
