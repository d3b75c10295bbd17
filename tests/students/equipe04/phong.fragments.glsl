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
    bool utiliseSpot;         // indique si on utilise des spots ou des sources ponctuelles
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
    vec4 couleur;       // contribution ambiante (émission + ambiantes)
    vec3 normale;
    vec3 lumiDir[3];
    vec3 obsVec;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

float calculerSpot( in vec3 D, in vec3 L, in vec3 N )
{
    float spotFacteur = 0.0;
    if ( dot( D, N ) >= 0 ) // comme dans l'exemple du cours
    {
        float cosGamma = dot( L, D );
        float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
        float c = LightSource.spotExponent;
        if ( utiliseDirect ) // style Direct3D
        {
            float cosOuter = pow( cosDelta, 1.01 + c / 2.0 );
            spotFacteur = smoothstep( cosOuter, cosDelta, cosGamma );
        }
        else // style OpenGL
        {
            spotFacteur = ( cosGamma > cosDelta ) ? 1.0 : 0.0;
        }
        // on applique l'exposant du spot (concentration de la lumière vers l'axe)
        if ( spotFacteur > 0.0 ) spotFacteur *= pow( cosGamma, c );
    }
    return( spotFacteur );
}

vec4 calculerReflexion( in int j, in vec3 L, in vec3 N, in vec3 O ) // pour la lumière j
{
    vec4 coul = vec4(0.0);

    // calculer la composante diffuse, seulement si la lumière éclaire ce côté
    float NdotL = max( 0.0, dot( N, L ) );
    if ( NdotL > 0.0 )
    {
        coul += FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

        // calculer la composante spéculaire (Blinn ou Phong)
        float spec = ( utiliseBlinn ) ?
                     dot( normalize( L + O ), N ) :  // Blinn
                     dot( reflect( -L, N ), O );     // Phong
        if ( spec > 0.0 )
            coul += FrontMaterial.specular * LightSource.specular[j] * pow( spec, FrontMaterial.shininess );
    }
    return( coul );
}

vec3 modifierNormale( in vec3 N )
{
    // la variation de la normale est codée dans [0,1] dans la texture
    vec3 couleur = texture( laTextureNorm, AttribsIn.texCoord ).rgb;
    vec3 dN = normalize( ( couleur - 0.5 ) * 2.0 );
    return( normalize( N + dN ) );
}

void main( void )
{
    // les vecteurs ont déjà été normalisés dans le nuanceur de sommets
    vec3 N = AttribsIn.normale;
    vec3 O = AttribsIn.obsVec;

    // placage de relief
    if ( iTexNorm != 0 ) N = modifierNormale( N );

    // la contribution ambiante vient du nuanceur de sommets
    vec4 coul = AttribsIn.couleur;

    for ( int j = 0 ; j < 3 ; ++j )
    {
        vec3 L = AttribsIn.lumiDir[j];
        vec4 reflexion = calculerReflexion( j, L, N, O );
        if ( utiliseSpot )
        {
            vec3 D = normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] );
            reflexion *= calculerSpot( D, L, N );
        }
        coul += reflexion;
    }
    coul = clamp( coul, 0.0, 1.0 );

    // appliquer la texture de couleur
    if ( iTexCoul != 0 )
    {
        vec4 couleurTexture = texture( laTextureCoul, AttribsIn.texCoord );
        // un texel bien foncé est plutôt transparent
        if ( length( couleurTexture.rgb ) < 0.5 ) discard;
        coul *= couleurTexture;
    }

    // pour le débogage : afficher la normale comme couleur
    if ( afficheNormales ) coul = vec4( 0.5 + 0.5 * N, 1.0 );

    FragColor = clamp( coul, 0.0, 1.0 );
}
