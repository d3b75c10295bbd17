#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - nuanceur de sommets de Gouraud
// L'illumination est calculée à chaque sommet, dans le repère de la caméra ;
// la couleur est ensuite interpolée sur le triangle (d'où les reflets « ratés » du cube).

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

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out VS_OUT
{
    vec4 couleur;
    vec2 texCoord;
} vs_out;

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

void main()
{
    vec4 posCamera = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCamera;

    vec3 N = normalize( matrNormale * Normal );   // normale unitaire (le modèle est mis à l'échelle)
    vec3 O = normalize( -posCamera.xyz );         // vers l'observateur, placé à l'origine

    // émission + ambiante globale, puis la somme des trois sources
    vec4 c = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int i = 0; i < 3; i++ )
    {
        vec3 L = normalize( ( matrVisu * LightSource.position[i] ).xyz - posCamera.xyz );
        vec3 D = normalize( mat3( matrVisu ) * -LightSource.spotDirection[i] );
        c += eclairageSource( i, N, L, O, D );
    }
    vs_out.couleur = c;   // la saturation à [0,1] se fait dans le nuanceur de fragments

    if ( afficheNormales == true ) vs_out.couleur = vec4( 0.5 * N + 0.5, 1.0 );

    // la texture glisse vers l'est : on soustrait le temps à s (le soleil se lève à l'est)
    vs_out.texCoord = vec2( TexCoord.s - tempsGlissement, TexCoord.t );
}
