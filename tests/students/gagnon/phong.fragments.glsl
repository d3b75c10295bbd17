#version 410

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

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

// ---- macros d'illumination ----
#define NB_SOURCES 3
#define LS  LightSource
#define MAT FrontMaterial
#define AMBIANT_GLOBAL      ( MAT.emission + MAT.ambient * LightModel.ambient )
#define AMBIANT(j)          ( MAT.ambient * LS.ambient[j] )
#define DIFFUS(j,NL)        ( MAT.diffuse * LS.diffuse[j] * (NL) )
#define SPECULAIRE(j,s)     ( MAT.specular * LS.specular[j] * pow( (s), MAT.shininess ) )
#define S_PHONG(L,N,O)      dot( reflect( -(L), (N) ), (O) )
#define S_BLINN(L,N,O)      dot( normalize( (L) + (O) ), (N) )
#define S_SPEC(L,N,O)       ( utiliseBlinn ? S_BLINN(L,N,O) : S_PHONG(L,N,O) )
// ---- macros des spots (annexe D.3) ----
#define COS_DELTA           cos( radians( LS.spotAngleOuverture ) )
#define COS_OUTER           pow( COS_DELTA, 1.01 + LS.spotExponent / 2.0 )
#define SPOT_OPENGL(cg)     ( (cg) > COS_DELTA ? pow( (cg), LS.spotExponent ) : 0.0 )
#define SPOT_D3D(cg)        smoothstep( COS_OUTER, COS_DELTA, (cg) )
#define SPOT(cg)            ( utiliseDirect ? SPOT_D3D(cg) : SPOT_OPENGL(cg) )
// ---- macros des textures ----
#define GLISSER(tc)         ( (tc) - vec2( tempsGlissement, 0.0 ) )
#define TROP_FONCE(t)       ( length( (t).rgb ) < 0.5 )
#define DN(tc)              normalize( ( texture( laTextureNorm, (tc) ).rgb - 0.5 ) * 2.0 )
#define PERTURBER(N,tc)     normalize( (N) + DN(tc) )

in Attribs {
    vec3 lumiDir[NB_SOURCES];
    vec3 spotDir[NB_SOURCES];
    vec3 normale;
    vec3 obsVec;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

vec4 eclairer( vec3 N, vec3 O )
{
    vec4 c = AMBIANT_GLOBAL;
    for ( int j = 0 ; j < NB_SOURCES ; ++j )
    {
        vec3 L = normalize( AttribsIn.lumiDir[j] );
        vec3 D = normalize( AttribsIn.spotDir[j] );
        float f = utiliseSpot ? SPOT( dot( L, D ) ) : 1.0;

        c += AMBIANT(j);
        float NL = dot( N, L );
        if ( NL > 0.0 )
        {
            c += f * DIFFUS( j, NL );
            float s = S_SPEC( L, N, O );
            if ( s > 0.0 ) c += f * SPECULAIRE( j, s );
        }
    }
    return clamp( c, 0.0, 1.0 );
}

void main( void )
{
    vec2 tc = GLISSER( AttribsIn.texCoord );

    vec3 N  = normalize( AttribsIn.normale );
    vec3 O  = normalize( AttribsIn.obsVec );
    vec3 Nb = ( iTexNorm != 0 ) ? PERTURBER( N, tc ) : N;   // normale avec relief

    vec4 texel = texture( laTextureCoul, tc );
    if ( TROP_FONCE( texel ) ) discard;

    FragColor = ( iTexCoul != 0 ) ? texel * eclairer( N, O ) : eclairer( Nb, O );

    if ( afficheNormales ) FragColor = vec4( 0.5 + 0.5 * Nb, 1.0 );
}
