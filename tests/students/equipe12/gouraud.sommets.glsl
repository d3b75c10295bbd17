#version 410

// Nuanceur de sommets du modèle d'illumination de Gouraud : la couleur est
// calculée à chaque sommet avec la même fonction eclairer() que pour Phong,
// puis interpolée par le rastériseur.

layout(std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];         // dans le repère du monde
    vec3 spotDirection[3];    // dans le repère du monde
    float spotExponent;
    float spotAngleOuverture; // en degrés
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout(std140) uniform MaterialParameters
{
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
} FrontMaterial;

layout(std140) uniform LightModelParameters
{
    vec4 ambient;   // couleur ambiante globale
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif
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

// les modèles, sous forme d'entiers pour les switch
const int SPEC_PHONG = 0;
const int SPEC_BLINN = 1;
const int SPOT_AUCUN = 0;
const int SPOT_OPENGL = 1;
const int SPOT_DIRECT3D = 2;

struct Source
{
    vec4 ambiante;
    vec4 diffuse;
    vec4 speculaire;
    vec3 L;   // du point vers la source, unitaire
    vec3 D;   // axe du spot, de la source vers elle-même (= -spotDirection), unitaire
};

// Tout l'apport d'une source : ambiante, diffuse, spéculaire, puis le spot.
vec4 eclairer( Source s, vec3 N, vec3 O, int modeleSpec, int modeleSpot,
               vec4 matAmbiant, vec4 matDiffus, vec4 matSpeculaire, float brillance,
               float angleSpotDeg, float exposantSpot )
{
    vec4 c = matAmbiant * s.ambiante;

    float NdotL = dot( N, s.L );
    if ( NdotL > 0.0 )
    {
        c += matDiffus * s.diffuse * NdotL;

        float spec;
        switch ( modeleSpec )
        {
        case SPEC_BLINN: spec = dot( normalize( s.L + O ), N ); break;  // B.N
        default:         spec = dot( reflect( -s.L, N ), O ); break;    // R.O
        }
        if ( spec > 0.0 ) c += matSpeculaire * s.speculaire * pow( spec, brillance );
    }

    // le facteur du spot s'applique à tout l'apport de la source (ambiante incluse)
    float cosGamma = dot( s.L, s.D );
    float cosDelta = cos( radians( angleSpotDeg ) );
    float facteur;
    switch ( modeleSpot )
    {
    case SPOT_OPENGL:
        facteur = ( cosGamma > cosDelta ) ? pow( cosGamma, exposantSpot ) : 0.0;
        break;
    case SPOT_DIRECT3D:
        {
            float cosOuter = pow( cosDelta, 1.01 + exposantSpot / 2.0 );
            facteur = smoothstep( cosOuter, cosDelta, cosGamma );
        }
        break;
    default:
        facteur = 1.0;
        break;
    }
    return c * facteur;
}

void main( void )
{
    vec4 posCam = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCam;

    vec3 pos = posCam.xyz;
    vec3 N = normalize( matrNormale * Normal );
    vec3 O = normalize( -pos );

    Source lum[3];
    for ( int j = 0 ; j < 3 ; ++j )
    {
        lum[j].ambiante   = LightSource.ambient[j];
        lum[j].diffuse    = LightSource.diffuse[j];
        lum[j].speculaire = LightSource.specular[j];
        lum[j].L = normalize( ( matrVisu * LightSource.position[j] ).xyz - pos );
        lum[j].D = normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] );
    }

    int modeleSpec = utiliseBlinn ? SPEC_BLINN : SPEC_PHONG;
    int modeleSpot = !utiliseSpot ? SPOT_AUCUN : ( utiliseDirect ? SPOT_DIRECT3D : SPOT_OPENGL );

    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int j = 0 ; j < 3 ; ++j )
        coul += eclairer( lum[j], N, O, modeleSpec, modeleSpot,
                          FrontMaterial.ambient, FrontMaterial.diffuse, FrontMaterial.specular,
                          FrontMaterial.shininess,
                          LightSource.spotAngleOuverture, LightSource.spotExponent );

    AttribsOut.couleur = clamp( coul, 0.0, 1.0 );

    // glissement selon s seulement (la Terre tourne vers l'est)
    AttribsOut.texCoord = TexCoord.st + vec2( -tempsGlissement, 0.0 );
}
