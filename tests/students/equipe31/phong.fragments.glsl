#version 410

layout(std140) uniform LightSourceParameters {
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];          // monde
    vec3 spotDirection[3];     // monde
    float spotExponent;
    float spotAngleOuverture;  // degrés
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout(std140) uniform MaterialParameters {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

layout(std140) uniform LightModelParameters {
    vec4 ambient;
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif {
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
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

// Facteur du spot (annexe D.3). D et L sont unitaires et pointent vers la source.
float facteurSpot( vec3 D, vec3 L )
{
    float cosGamma = dot( L, D );
    float cosInner = cos( radians( LightSource.spotAngleOuverture ) );
    if ( utiliseDirect )
    {
        float cosOuter = pow( cosInner, 1.01 + LightSource.spotExponent / 2.0 );
        return smoothstep( cosOuter, cosInner, cosGamma );
    }
    return ( cosGamma > cosInner ) ? pow( cosGamma, LightSource.spotExponent ) : 0.0;
}

// Accumule l'apport diffus et l'apport spéculaire de la source j.
// Ils sont gardés séparés : seule la partie diffuse (et ambiante) est
// modulée par la texture, le reflet spéculaire reste de la couleur de la lumière.
void accumulerSource( int j, vec3 L, vec3 N, vec3 O, float spot,
                      inout vec3 diffus, inout vec3 speculaire )
{
    float NdotL = dot( N, L );
    if ( NdotL <= 0.0 ) return;

    diffus += spot * NdotL * FrontMaterial.diffuse.rgb * LightSource.diffuse[j].rgb;

    float s = utiliseBlinn ? dot( normalize( L + O ), N ) : dot( reflect( -L, N ), O );
    if ( s > 0.0 )
        speculaire += spot * pow( s, FrontMaterial.shininess ) * FrontMaterial.specular.rgb * LightSource.specular[j].rgb;
}

void main( void )
{
    vec3 texel = texture( laTextureCoul, AttribsIn.texCoord ).rgb;
    if ( length( texel ) < 0.5 ) discard;

    vec3 N = normalize( AttribsIn.normale );
    if ( iTexNorm != 0 )
    {
        vec3 dN = normalize( ( texture( laTextureNorm, AttribsIn.texCoord ).rgb - 0.5 ) * 2.0 );
        N = normalize( N + dN );
    }
    vec3 O = normalize( AttribsIn.obsVec );

    vec3 diffus = FrontMaterial.emission.rgb + FrontMaterial.ambient.rgb * LightModel.ambient.rgb;
    vec3 speculaire = vec3( 0.0 );
    for ( int j = 0; j < 3; ++j )
    {
        vec3 L = normalize( AttribsIn.lumiDir[j] );
        vec3 D = normalize( AttribsIn.spotDir[j] );
        float spot = utiliseSpot ? facteurSpot( D, L ) : 1.0;

        diffus += FrontMaterial.ambient.rgb * LightSource.ambient[j].rgb;
        accumulerSource( j, L, N, O, spot, diffus, speculaire );
    }

    vec3 c = texel * diffus + speculaire;
    FragColor = vec4( clamp( c, 0.0, 1.0 ), 1.0 );

    if ( afficheNormales ) FragColor = vec4( N * 0.5 + 0.5, 1.0 );
}
