#version 410

// INF2705 TP3 -- Gouraud : l'illumination est évaluée à chaque sommet,
// puis les deux couleurs (ambiante+diffuse, spéculaire) sont interpolées.

layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];       // repère du monde
    vec3 spotDirection[3];  // repère du monde, de la source vers l'extérieur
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
    bool utiliseSpot;
    bool utiliseBlinn;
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

in vec4 Vertex;
in vec3 Normal;
in vec2 TexCoord;

out Attribs {
    vec4 couleurAD;   // émission + ambiante + diffuse
    vec4 couleurS;    // spéculaire (ajoutée après la texture)
    vec2 texCoord;
} AttribsOut;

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

void main( void )
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;

    vec3 pos = posVisu.xyz;
    vec3 N = normalize( matrNormale * Normal );
    vec3 O = normalize( -pos );

    vec4 ambiant = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    vec4 diffus = vec4( 0.0 );
    vec4 specul = vec4( 0.0 );

    for ( int j = 0 ; j < NLUMI ; ++j )
    {
        vec3 L = normalize( ( matrVisu * LightSource.position[j] ).xyz - pos );
        vec3 D = normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] );
        float fact = utiliseSpot ? facteurSpot( L, D ) : 1.0;

        ambiant += FrontMaterial.ambient * LightSource.ambient[j];
        ajouterSource( j, N, L, O, fact, diffus, specul );
    }

    AttribsOut.couleurAD = ambiant + diffus;
    AttribsOut.couleurS = specul;
    AttribsOut.texCoord = TexCoord - vec2( tempsGlissement, 0.0 );
}
