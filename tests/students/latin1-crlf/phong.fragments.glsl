#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - nuanceur de fragments de Phong
// Éclairage par fragment, placage de relief (annexe D.2) et spots (annexe D.3).

// ---- Blocs de variables uniformes (UBO), même ordre que dans main.cpp ----
layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];          // repère du monde
    vec3 spotDirection[3];     // repère du monde (pas unitaire !)
    float spotExponent;
    float spotAngleOuverture;  // en degrés (°)
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout (std140) uniform MaterialParameters
{
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

layout (std140) uniform LightModelParameters
{
    vec4 ambient;   // ambiante globale
    bool twoSide;   // éclairage des deux côtés (pas utilisé)
} LightModel;

layout (std140) uniform varsUnif
{
    int typeIllumination;   // 0 : Gouraud, 1 : Phong
    bool utiliseSpot;       // « y »
    bool utiliseBlinn;      // « r »
    bool utiliseDirect;     // « d »
    bool afficheNormales;   // « n »
    float tempsGlissement;  // décalage de la texture
    int iTexCoul;           // « t »
    int iTexNorm;           // « e »
};

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in VS_OUT
{
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} fs_in;

out vec4 FragColor;

// Facteur du spot selon l'annexe D.3 (style OpenGL ou Direct3D).
// D : direction du spot (vers la lumière), L : direction vers la lumière ; les deux unitaires.
float facteurDuSpot( vec3 D, vec3 L )
{
    float cosGamma = dot( L, D );
    float cosDelta = cos( radians( LightSource.spotAngleOuverture ) ); // l'angle est en degrés °
    float c = LightSource.spotExponent;

    if ( utiliseDirect == true )
    {
        // Direct3D : cône intérieur = delta, cône extérieur = cos(delta)^(1.01+c/2)
        float cosExterieur = pow( cosDelta, 1.01 + c / 2.0 );
        return smoothstep( cosExterieur, cosDelta, cosGamma );
    }
    // OpenGL : à l'intérieur du cône seulement
    if ( cosGamma > cosDelta )
        return pow( cosGamma, c );
    return 0.0;
}

// Éclairage (ambiant + diffus + spéculaire) d'une source ; tous les vecteurs sont unitaires.
vec4 eclairageSource( int i, vec3 N, vec3 L, vec3 O, vec3 D )
{
    vec4 resultat = FrontMaterial.ambient * LightSource.ambient[i];

    float NdotL = dot( N, L );
    if ( NdotL > 0.0 )
    {
        resultat += FrontMaterial.diffuse * LightSource.diffuse[i] * NdotL;

        float spec;
        if ( utiliseBlinn == true )
            spec = dot( normalize( L + O ), N );  // Blinn : bissectrice · normale
        else
            spec = dot( reflect( -L, N ), O );    // Phong : réflexion · observateur
        if ( spec > 0.0 )
            resultat += FrontMaterial.specular * LightSource.specular[i] * pow( spec, FrontMaterial.shininess );
    }

    // le spot atténue toute la contribution de la source, ambiante comprise
    if ( utiliseSpot == true )
        resultat *= facteurDuSpot( D, L );

    return resultat;
}

// Placage de relief, façon simplifiée de l'annexe D.2 : la texture encode la variation de la normale de [-1,1] dans [0,1].
vec3 normaleAvecRelief( vec3 N )
{
    vec3 couleurNormale = texture( laTextureNorm, fs_in.texCoord ).rgb;
    vec3 dN = ( couleurNormale - 0.5 ) * 2.0;   // ramène [0,1] à [-1,1]
    return normalize( N + dN );
}

void main()
{
    vec4 texel = texture( laTextureCoul, fs_in.texCoord );

    // texel foncé => fragment transparent (on le jette)
    if ( ( texel.r + texel.g + texel.b ) / 3.0 < 0.5 )
        discard;

    vec3 N = normalize( fs_in.normale );
    if ( iTexNorm != 0 ) N = normaleAvecRelief( N );
    vec3 O = normalize( fs_in.obsVec );

    // émission + ambiante globale, puis la somme des trois sources
    vec4 c = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int i = 0; i < 3; i++ )
        c += eclairageSource( i, N, normalize( fs_in.lumiDir[i] ), O, normalize( fs_in.spotDir[i] ) );

    FragColor = clamp( c, 0.0, 1.0 ) * texel;

    if ( afficheNormales == true ) FragColor = vec4( 0.5 * N + 0.5, 1.0 );
}
