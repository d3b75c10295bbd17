#version 410

// INF2705 TP3 -- Phong : l'illumination est évaluée à chaque fragment.

layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];
    vec3 spotDirection[3];
    float spotExponent;
    float spotAngleOuverture;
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
    bool utiliseSpot;
    bool utiliseBlinn;
    bool utiliseDirect;
    bool afficheNormales;
    float tempsGlissement;
    int iTexCoul;
    int iTexNorm;
};

uniform mat4 matrVisu;

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in Attribs {
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

const int NLUMI = 3;

// Facteur du spot (annexe D.3). L et D sont unitaires, D pointe vers la source.
float facteurSpot( in vec3 L, in vec3 D )
{
    float cosGamma = dot( L, D );
    float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
    float c = LightSource.spotExponent;

    if ( utiliseDirect )
    {
        // Direct3D : transition douce entre le cône extérieur et le cône intérieur
        float cosInner = cosDelta;
        float cosOuter = pow( cosDelta, ( 1.01 + c ) / 2.0 );
        return smoothstep( cosOuter, cosInner, cosGamma );
    }
    // OpenGL : cos(gamma)^c à l'intérieur du cône, 0 à l'extérieur
    return ( cosGamma > cosDelta ) ? pow( cosGamma, c ) : 0.0;
}

// Ajoute la contribution diffuse et spéculaire de la source j
void ajouterSource( in int j, in vec3 N, in vec3 L, in vec3 O, in float fact,
                    inout vec4 diffus, inout vec4 specul )
{
    float NdotL = dot( N, L );
    if ( NdotL <= 0.0 ) return;

    diffus += fact * FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

    // Phong : R.O ; Blinn : B.N avec B la bissectrice de L et O
    float s = utiliseBlinn ? dot( L + O, N )
                           : dot( reflect( -L, N ), O );
    if ( s > 0.0 )
        specul += fact * FrontMaterial.specular * LightSource.specular[j] * pow( s, FrontMaterial.shininess );
}

// Placage de relief simplifié (annexe D.2)
vec3 perturberNormale( in vec3 N )
{
    vec3 couleur = texture( laTextureNorm, AttribsIn.texCoord ).rgb;
    vec3 dN = normalize( ( couleur - 0.5 ) * 2.0 );
    return normalize( N + dN );
}

void main( void )
{
    vec4 texel = texture( laTextureCoul, AttribsIn.texCoord );

    // un texel foncé est affiché transparent
    if ( length( texel.rgb ) < 0.5 ) discard;

    vec3 N = normalize( AttribsIn.normale );
    if ( iTexNorm != 0 ) N = perturberNormale( N );
    vec3 O = normalize( AttribsIn.obsVec );

    vec4 ambiant = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    vec4 diffus = vec4( 0.0 );
    vec4 specul = vec4( 0.0 );

    for ( int j = 0 ; j < NLUMI ; ++j )
    {
        vec3 L = normalize( AttribsIn.lumiDir[j] );
        vec3 D = normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] );
        float fact = utiliseSpot ? facteurSpot( L, D ) : 1.0;

        ambiant += FrontMaterial.ambient * LightSource.ambient[j];
        ajouterSource( j, N, L, O, fact, diffus, specul );
    }

    // la texture module l'ambiante et la diffuse ; la spéculaire reste blanche par-dessus
    FragColor = clamp( texel * ( ambiant + diffus ) + specul, 0.0, 1.0 );

    if ( afficheNormales ) FragColor = vec4( 0.5 + 0.5 * N, 1.0 );
}
