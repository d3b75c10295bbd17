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

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsOut;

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

void main( void )
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;

    vec3 N = normalize( matrNormale * Normal );
    vec3 O = normalize( -pos );

    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int j = 0 ; j < 3 ; j++ )
    {
        vec3 L = normalize( ( matrVisu * LightSource.position[j] ).xyz - pos );
        vec3 D = normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] );
        float f = utiliseSpot ? calculerSpot( D, L, N ) : 1.0;
        coul += FrontMaterial.ambient * LightSource.ambient[j]
              + f * calculerReflexion( j, L, N, O );
    }
    AttribsOut.couleur = clamp( coul, 0.0, 1.0 );

    AttribsOut.texCoord = TexCoord.st - vec2( tempsGlissement, 0.0 );
}
