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
    bool utiliseSpot;         // indique si on utilise un spot style OpenGL ou Direct3D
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
uniform sampler2D laTextureNorm;

/////////////////////////////////////////////////////////////////

in Attribs {
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

// Facteur du spot, comme dans l'exemple du cours (06-IlluminationTheieresSpot)
float calculerSpot( in vec3 D, in vec3 L, in vec3 N )
{
    float spotFacteur = 0.0;
    if ( dot( D, N ) >= 0.0 ) // la surface fait face au spot
    {
        float cosGamma = dot( L, D );
        float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
        if ( utiliseDirect ) // style Direct3D
        {
            float cosInner = cosDelta;
            float cosOuter = pow( cosDelta, 1.01 + LightSource.spotExponent / 2.0 );
            spotFacteur = smoothstep( cosOuter, cosInner, cosGamma );
        }
        else // style OpenGL
        {
            if ( cosGamma > cosDelta ) spotFacteur = pow( cosGamma, LightSource.spotExponent );
        }
    }
    return( spotFacteur );
}

// Réflexion diffuse et spéculaire de la source j
vec4 calculerReflexion( in int j, in vec3 L, in vec3 N, in vec3 O )
{
    vec4 coul = vec4(0.0);

    float NdotL = dot( N, L );
    if ( NdotL > 0.0 )
    {
        // composante diffuse
        coul += FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

        // composante spéculaire (Blinn ou Phong)
        float spec = utiliseBlinn ?
                     dot( normalize( L + O ), N ) :
                     dot( reflect( -L, N ), O );
        if ( spec > 0.0 )
            coul += FrontMaterial.specular * LightSource.specular[j] * pow( spec, FrontMaterial.shininess );
    }
    return( coul );
}

// Placage de relief (annexe D.2)
vec3 modifierNormale( in vec3 N, in vec2 tc )
{
    vec3 couleur = texture( laTextureNorm, tc ).rgb;
    vec3 dN = normalize( ( couleur - 0.5 ) * 2.0 );
    return normalize( N + dN );
}

void main( void )
{
    // la texture glisse selon s (vers l'est sur la sphère)
    vec2 tc = AttribsIn.texCoord - vec2( tempsGlissement, 0.0 );

    // vecteurs unitaires
    vec3 N = normalize( AttribsIn.normale );
    vec3 O = normalize( AttribsIn.obsVec );
    if ( iTexNorm != 0 ) N = modifierNormale( N, tc );

    // couleur de base: émission + ambiante globale
    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;

    for ( int j = 0 ; j < 3 ; ++j )
    {
        vec3 L = normalize( AttribsIn.lumiDir[j] );
        vec3 D = normalize( AttribsIn.spotDir[j] );

        float fact = utiliseSpot ? calculerSpot( D, L, N ) : 1.0;
        coul += fact * calculerReflexion( j, L, N, O );
    }
    coul = clamp( coul, 0.0, 1.0 );

    // la couleur de la texture module la couleur calculée
    vec4 couleurTexture = texture( laTextureCoul, tc );
    if ( length( couleurTexture.rgb ) < 0.5 ) discard;

    FragColor = coul * couleurTexture;

    // pour le débogage
    if ( afficheNormales ) FragColor = vec4( 0.5 + 0.5 * N, 1.0 );
}
