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

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

/////////////////////////////////////////////////////////////////

in Attribs {
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec3 normale;
    vec3 obsVec;
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

// Calcul du facteur du spot (annexe D.3).
// D : direction du spot (vers la source, dans le repère de la caméra), unitaire
// L : direction du point vers la source, unitaire
// N : normale, unitaire
float calculerSpot( in vec3 D, in vec3 L, in vec3 N )
{
    float spotFacteur = 0.0;
    // comme dans l'exemple du cours : pas de lumière du spot si la surface est de l'autre côté
    if ( dot( D, N ) >= 0.0 )
    {
        float cosGamma = dot( L, D );
        float cosDelta = cos( radians( LightSource.spotAngleOuverture ) ); // l'angle est en degrés!
        if ( utiliseDirect )
        {
            // style Direct3D : transition douce entre le cône extérieur et le cône intérieur
            float cosInner = cosDelta;
            float cosOuter = pow( cosDelta, 1.01 + LightSource.spotExponent / 2.0 );
            spotFacteur = smoothstep( cosOuter, cosInner, cosGamma );
        }
        else
        {
            // style OpenGL : (cos gamma)^c à l'intérieur du cône, 0 à l'extérieur
            spotFacteur = ( cosGamma > cosDelta ) ? pow( cosGamma, LightSource.spotExponent ) : 0.0;
        }
    }
    return spotFacteur;
}

// Calcul des réflexions diffuse et spéculaire de la source j.
// (la composante ambiante arrive déjà calculée du nuanceur de sommets)
vec4 calculerReflexion( in int j, in vec3 L, in vec3 N, in vec3 O )
{
    vec4 coul = vec4( 0.0 );

    // réflexion diffuse : seulement si la lumière arrive du bon côté de la surface
    float NdotL = dot( N, L );
    if ( NdotL > 0.0 )
    {
        coul += FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

        // réflexion spéculaire : Blinn (bissectrice) ou Phong (rayon réfléchi)
        float spec = utiliseBlinn ?
                     dot( normalize( L + O ), N ) :     // B.N
                     dot( reflect( -L, N ), O );        // R.O
        if ( spec > 0.0 )
            coul += FrontMaterial.specular * LightSource.specular[j] * pow( spec, FrontMaterial.shininess );
    }
    return coul;
}

// Placage de relief (annexe D.2) : perturber la normale selon la texture de normales
vec3 modifierNormale( in vec3 N, in vec2 texCoord )
{
    vec3 couleur = texture( laTextureNorm, texCoord ).rgb;
    vec3 dN = normalize( ( couleur - 0.5 ) * 2.0 ); // [0,1] -> [-1,+1]
    return normalize( N + dN );
}

void main( void )
{
    // la texture glisse selon s avec le temps
    vec2 texCoord = AttribsIn.texCoord - vec2( tempsGlissement, 0.0 );

    // les vecteurs interpolés ne sont plus unitaires : on les normalise
    vec3 N = normalize( AttribsIn.normale );
    vec3 O = normalize( AttribsIn.obsVec );

    // placage de relief si une texture de normales est choisie
    if ( iTexNorm != 0 ) N = modifierNormale( N, texCoord );

    // la partie ambiante vient du nuanceur de sommets
    vec4 coul = AttribsIn.couleur;

    // ajouter la réflexion de chacune des trois sources
    for ( int j = 0 ; j < 3 ; ++j )
    {
        vec3 L = normalize( AttribsIn.lumiDir[j] );
        vec3 D = normalize( AttribsIn.spotDir[j] );
        float facteur = utiliseSpot ? calculerSpot( D, L, N ) : 1.0;
        coul += facteur * calculerReflexion( j, L, N, O );
    }

    // on garde la couleur dans [0,1]
    coul = clamp( coul, 0.0, 1.0 );

    // texel de la texture de couleurs (blanc si aucune texture n'est choisie)
    vec4 couleurTexture = texture( laTextureCoul, texCoord );

    // un texel trop foncé est affiché transparent
    if ( length( couleurTexture.rgb ) < 0.5 ) discard;

    // la couleur illuminée est modulée par la texture
    FragColor = coul * couleurTexture;

    // pour le débogage : afficher la normale comme couleur
    if ( afficheNormales ) FragColor = vec4( 0.5 + 0.5 * N, 1.0 );
}
