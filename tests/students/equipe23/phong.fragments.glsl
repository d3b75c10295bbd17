#version 410

layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];      // repère du monde
    vec3 spotDirection[3]; // repère du monde
    float spotExponent;
    float spotAngleOuverture; // en degrés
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
    vec4 ambient;
    bool twoSide;
} LightModel;

layout (std140) uniform varsUnif
{
    int typeIllumination;
    bool utiliseBlinn;
    bool utiliseSpot;
    bool utiliseDirect;
    bool afficheNormales;
    float tempsGlissement;
    int iTexCoul;
    int iTexNorm;
};

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in Attribs {
    vec4 couleur;
    vec3 normale;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec3 obsVec;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

// facteur du spot (annexe D.3) ; D : axe du spot vers la source, L : vers la source
float calculerSpot( in vec3 D, in vec3 L, in vec3 N )
{
    float spotFacteur = 0.0;
    if ( dot( D, N ) >= 0.0 )
    {
        float cosGamma = dot( L, D );
        float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
        float c = LightSource.spotExponent;
        if ( utiliseDirect )
        {
            float cosOuter = pow( cosDelta, 1.01 + c / 2.0 );
            spotFacteur = smoothstep( cosDelta, cosOuter, cosGamma );
        }
        else
        {
            spotFacteur = ( cosGamma > cosDelta ) ? pow( cosGamma, c ) : 0.0;
        }
    }
    return spotFacteur;
}

float termeSpeculaire( in vec3 L, in vec3 N, in vec3 O )
{
    float s = utiliseBlinn ? dot( normalize( L + O ), N )   // B.N
                           : dot( reflect( -L, N ), O );    // R.O
    return ( s > 0.0 ) ? pow( s, FrontMaterial.shininess ) : 0.0;
}

// diffuse + spéculaire de la source j (l'ambiante est faite à part)
vec4 calculerReflexion( in int j, in vec3 L, in vec3 N, in vec3 O )
{
    float NdotL = dot( N, L );
    if ( NdotL <= 0.0 ) return vec4( 0.0 );
    return FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL
         + FrontMaterial.specular * LightSource.specular[j] * termeSpeculaire( L, N, O );
}

// placage de relief (annexe D.2)
vec3 modifierNormale( in vec3 N )
{
    vec3 couleur = texture( laTextureNorm, AttribsIn.texCoord ).rgb;
    vec3 dN = normalize( ( couleur - 0.5 ) * 2.0 );
    return normalize( N + dN );
}

void main( void )
{
    vec3 N = normalize( AttribsIn.normale );
    if ( iTexNorm != 0 ) N = modifierNormale( N );
    vec3 O = normalize( AttribsIn.obsVec );

    // émission et ambiantes (calculées dans le nuanceur de sommets)
    vec4 coul = AttribsIn.couleur;

    for ( int j = 0 ; j < 3 ; j++ )
    {
        vec3 L = normalize( AttribsIn.lumiDir[j] );
        vec3 D = normalize( AttribsIn.spotDir[j] );
        float f = utiliseSpot ? calculerSpot( D, L, N ) : 1.0;
        coul += f * calculerReflexion( j, L, N, O );
    }
    coul = clamp( coul, 0.0, 1.0 );

    // texture de couleurs
    vec4 texel = texture( laTextureCoul, AttribsIn.texCoord );
    if ( length( texel ) < 0.5 ) discard;   // texels foncés transparents

    FragColor = coul * texel;
    if ( afficheNormales ) FragColor = vec4( 0.5 * N + 0.5, 1.0 );
}
