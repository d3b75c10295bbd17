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

// Définition des paramètres des matériaux
layout (std140) uniform MaterialParameters
{
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

// Définition des paramètres globaux du modèle de lumière
layout (std140) uniform LightModelParameters
{
    vec4 ambient;       // couleur ambiante globale
    bool twoSide;       // éclairage sur les deux côtés ou un seul?
} LightModel;

layout (std140) uniform varsUnif
{
    // partie 1: illumination
    int typeIllumination;     // 0:Gouraud, 1:Phong
    bool utiliseBlinn;        // indique si on veut utiliser modèle spéculaire de Blinn ou Phong
    bool utiliseSpot;         // indique si on utilise un spot ou une lumière ponctuelle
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
    vec4 couleur;
    vec2 texCoord;
} AttribsOut;

float calculerSpot( in vec3 D, in vec3 L, in vec3 N )
{
    float spotFacteur = 0.0;

    // cos(gamma) : angle entre la direction du spot et la direction vers le point
    float cosGamma = dot( L, D );
    // cos(delta) : angle d'ouverture du spot (donné en degrés)
    float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
    float c = LightSource.spotExponent;

    if ( utiliseDirect ) // style Direct3D
    {
        float cosInner = cosDelta;
        float cosOuter = pow( cosDelta, 1.01 + c / 2.0 );
        spotFacteur = smoothstep( cosOuter, cosInner, cosGamma );
    }
    else // style OpenGL
    {
        spotFacteur = ( cosGamma > cosDelta ) ? pow( cosGamma, c ) : 0.0;
    }
    return( spotFacteur );
}

vec4 calculerReflexion( in int j, in vec3 L, in vec3 N, in vec3 O ) // pour la lumière j
{
    vec4 coul = vec4(0);

    // calcul de l'éclairage seulement si le produit scalaire est positif
    float NdotL = max( 0.0, dot( N, L ) );
    if ( NdotL > 0.0 )
    {
        // calcul de la composante diffuse
        coul += FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

        // calcul de la composante spéculaire (Blinn ou Phong : spec = BdotN ou RdotO )
        float spec = ( utiliseBlinn ?
                       dot( normalize( L + O ), N ) : // dot( B, N )
                       dot( reflect( -L, N ), O ) ); // dot( R, O )
        if ( spec > 0 ) coul += FrontMaterial.specular * LightSource.specular[j] * pow( spec, FrontMaterial.shininess );
    }
    return( coul );
}

void main( void )
{
    // transformation standard du sommet
    gl_Position = matrProj * matrVisu * matrModel * Vertex;

    // calculer la normale, la position et le vecteur vers l'observateur dans le repère de la caméra
    vec3 N = normalize( matrNormale * Normal );
    vec3 pos = ( matrVisu * matrModel * Vertex ).xyz;
    vec3 O = normalize( -pos ); // =(0-pos)

    // composante ambiante : émission + ambiante du modèle + ambiante de chaque source
    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;

    for ( int j = 0 ; j < 3 ; ++j )
    {
        coul += FrontMaterial.ambient * LightSource.ambient[j];

        // vecteur de la direction vers la lumière
        vec3 L = normalize( ( matrVisu * LightSource.position[j] ).xyz - pos );
        vec4 reflexion = calculerReflexion( j, L, N, O );
        if ( utiliseSpot )
        {
            vec3 D = normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] );
            reflexion *= calculerSpot( D, L, N );
        }
        coul += reflexion;
    }

    // la couleur calculée au sommet, qui sera interpolée
    AttribsOut.couleur = clamp( coul, 0.0, 1.0 );

    if ( afficheNormales ) AttribsOut.couleur = vec4( 0.5 + 0.5 * N, 1.0 );

    // coordonnées de texture, décalées selon le temps (la Terre tourne vers l'est)
    AttribsOut.texCoord = TexCoord.st;
    AttribsOut.texCoord.s -= tempsGlissement;
}
