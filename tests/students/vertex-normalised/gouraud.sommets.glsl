#version 410

// Gouraud : tout le calcul d'illumination est fait ici, au sommet

layout(std140) uniform LightSourceParameters {
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];        // repère du monde
    vec3 spotDirection[3];   // repère du monde
    float spotExponent;
    float spotAngleOuverture; // en degrés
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
in vec4 TexCoord;

// la spéculaire est gardée à part pour l'ajouter après la texture
out VS_OUT {
    vec4 couleurAD;   // émission + ambiante + diffuse
    vec4 couleurS;    // spéculaire
    vec2 texCoord;
} vs_out;

const int NLUMI = 3;

// facteur du spot (annexe D.3), L et D unitaires
float facteurSpot( vec3 L, vec3 D )
{
    float cosGamma = dot( L, D );
    float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
    float c = LightSource.spotExponent;
    if ( utiliseDirect )
    {
        float cosOuter = pow( cosDelta, 1.01 + c / 2.0 );
        return smoothstep( cosOuter, cosDelta, cosGamma );
    }
    return ( cosGamma > cosDelta ) ? pow( cosGamma, c ) : 0.0;
}

void main()
{
    vec4 posVisu = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posVisu;
    vec3 pos = posVisu.xyz;

    vec3 N = normalize( matrNormale * Normal );
    vec3 O = normalize( -pos );

    vec4 ambiant = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    vec4 diffus = vec4( 0.0 );
    vec4 speculaire = vec4( 0.0 );

    for ( int j = 0; j < NLUMI; j++ )
    {
        vec3 L = normalize( ( matrVisu * LightSource.position[j] ).xyz - pos );
        ambiant += FrontMaterial.ambient * LightSource.ambient[j];

        float NdotL = dot( N, L );
        if ( NdotL <= 0.0 ) continue; // lumière derrière la surface

        // le spot ne touche que la diffuse et la spéculaire
        float f = 1.0;
        if ( utiliseSpot )
            f = facteurSpot( L, normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] ) );

        diffus += f * FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

        float s;
        if ( utiliseBlinn )
            s = dot( normalize( L + O ), N );   // Blinn
        else
            s = dot( reflect( -L, N ), O );     // Phong
        if ( s > 0.0 )
            speculaire += f * FrontMaterial.specular * LightSource.specular[j] * pow( s, FrontMaterial.shininess );
    }

    vs_out.couleurAD = ambiant + diffus;
    vs_out.couleurS = speculaire;
    vs_out.texCoord = TexCoord.st;
}
