#version 410

/*
 * Note : je fais tout l'eclairage dans le repere du MONDE (pas celui de la camera).
 * Les lumieres sont deja donnees dans le monde, il suffit d'y amener le point,
 * la normale et l'oeil. Le resultat est le meme car la visualisation est une
 * transformation rigide (rotation + translation), qui conserve les angles.
 */

layout (std140) uniform LightSourceParameters
{
    vec4  ambient[3];
    vec4  diffuse[3];
    vec4  specular[3];
    vec4  position[3];        /* repere du monde */
    vec3  spotDirection[3];   /* repere du monde, pas unitaire */
    float spotExponent;
    float spotAngleOuverture; /* en degres */
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout (std140) uniform MaterialParameters
{
    vec4  emission;
    vec4  ambient;
    vec4  diffuse;
    vec4  specular;
    float shininess;
} FrontMaterial;

layout (std140) uniform LightModelParameters
{
    vec4 ambient;
    bool twoSide;
} LightModel;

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

uniform mat4 matrVisu;
uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in vec3 posMonde;
in vec3 normaleMonde;
in vec2 coordTex;

out vec4 FragColor;

/* Facteur du spot (annexe D.3). D : axe du spot (vers la source), L : vers la source. */
float facteurSpot( vec3 D, vec3 L )
{
    float cosGamma = dot( L, D );
    float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
    float c = LightSource.spotExponent;
    float facteur;
    if ( utiliseDirect )
    {
        /* Direct3D : transition douce entre le cone exterieur et le cone interieur */
        float cosExt = pow( cosDelta, 1.01 + c / 2.0 );
        facteur = smoothstep( cosExt, cosDelta, cosGamma );
    }
    else
    {
        /* OpenGL : coupure nette au bord du cone */
        if ( cosGamma > cosDelta ) facteur = pow( cosGamma, c );
        else                       facteur = 0.0;
    }
    return facteur;
}

/* Diffus + speculaire de la source i ; N, L, O unitaires (repere du monde). */
vec4 diffusSpeculaire( int i, vec3 N, vec3 L, vec3 O )
{
    float NL = dot( N, L );
    if ( NL <= 0.0 ) return vec4( 0.0 );

    vec4 resultat = FrontMaterial.diffuse * LightSource.diffuse[i] * NL;

    float s;
    if ( utiliseBlinn ) s = dot( normalize( L + O ), N );  /* bissectrice */
    else                s = dot( reflect( -L, N ), O );    /* rayon reflechi */
    if ( s > 0.0 )
        resultat += FrontMaterial.specular * LightSource.specular[i] * pow( s, FrontMaterial.shininess );

    return resultat;
}

/* Position de l'observateur dans le monde : l'origine de la camera ramenee dans le monde. */
vec3 positionOeil()
{
    return vec3( inverse( matrVisu ) * vec4( 0.0, 0.0, 0.0, 1.0 ) );
}

/* Couleur complete au point P (monde) de normale N (unitaire). */
vec4 eclairer( vec3 P, vec3 N )
{
    vec3 O = normalize( positionOeil() - P );

    vec4 couleur = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int i = 0; i < 3; i++ )
    {
        vec3 L = normalize( LightSource.position[i].xyz - P );
        vec4 contribution = diffusSpeculaire( i, N, L, O );
        if ( utiliseSpot )
            contribution *= facteurSpot( normalize( -LightSource.spotDirection[i] ), L );
        couleur += FrontMaterial.ambient * LightSource.ambient[i] + contribution;
    }
    return clamp( couleur, 0.0, 1.0 );
}

/*
 * Placage de relief (annexe D.2). La perturbation dN de la simplification du TP
 * est exprimee dans le repere de la camera : je la ramene dans le monde avec la
 * rotation inverse de la visualisation (transposee de mat3(matrVisu)).
 */
vec3 perturberNormale( vec3 N )
{
    vec3 dN = normalize( ( texture( laTextureNorm, coordTex ).rgb - 0.5 ) * 2.0 );
    dN = transpose( mat3( matrVisu ) ) * dN;
    return normalize( N + dN );
}

void main()
{
    vec4 texel = texture( laTextureCoul, coordTex );
    if ( length( texel.rgb ) < 0.5 ) discard;   /* texel fonce : transparent */

    vec3 N = normalize( normaleMonde );
    if ( iTexNorm != 0 ) N = perturberNormale( N );

    if ( afficheNormales ) FragColor = vec4( 0.5 * N + 0.5, 1.0 );
    else                   FragColor = eclairer( posMonde, N ) * texel;
}
