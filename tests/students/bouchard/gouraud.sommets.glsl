#version 410

// ===== blocs de variables uniformes (UBO) =====
layout (std140) uniform LightSourceParameters
{
    vec4 ambient[3];
    vec4 diffuse[3];
    vec4 specular[3];
    vec4 position[3];      // repere du monde
    vec3 spotDirection[3]; // repere du monde
    float spotExponent;
    float spotAngleOuverture; // en degres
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

layout(location=0) in vec4 Vertex;
layout(location=2) in vec3 Normal;
layout(location=8) in vec4 TexCoord;

out Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsOut;

// ===== fonctions d'eclairage =====
// (les memes fonctions sont copiees dans gouraud.sommets.glsl et phong.fragments.glsl :
//  Gouraud les appelle pour chaque sommet, Phong pour chaque fragment)

// facteur du spot j (D, L, N unitaires, repere camera)
float facteurSpot( vec3 D, vec3 L, vec3 N )
{
    if ( dot( D, N ) < 0.0 ) return 0.0;   // comme l'exemple du cours
    float cosGamma = dot( L, D );
    float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
    if ( utiliseDirect )
    {
        float cosOuter = pow( cosDelta, 1.01 + LightSource.spotExponent / 2.0 );
        return smoothstep( cosOuter, cosDelta, cosGamma );
    }
    else
    {
        if ( cosGamma > cosDelta ) return pow( cosGamma, LightSource.spotExponent );
        return 0.0;
    }
}

// contribution complete (ambiante + diffuse + speculaire) de la source j
// N, L, O : unitaires, repere camera ; D : axe du spot vers la source
vec4 eclairerSource( int j, vec3 N, vec3 L, vec3 O, vec3 D )
{
    vec4 amb  = FrontMaterial.ambient * LightSource.ambient[j];
    vec4 diff = vec4( 0.0 );
    vec4 spec = vec4( 0.0 );

    float NdotL = dot( N, L );
    if ( NdotL > 0.0 )
    {
        diff = FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

        float s;
        if ( utiliseBlinn )
        {
            vec3 B = normalize( L + O );      // bissectrice
            s = dot( B, N );
        }
        else
        {
            vec3 R = reflect( L, N );         // rayon reflechi
            s = dot( R, O );
        }
        if ( s > 0.0 )
            spec = FrontMaterial.specular * LightSource.specular[j] * pow( s, FrontMaterial.shininess );
    }

    vec4 c = amb + diff + spec;
    if ( utiliseSpot ) c *= facteurSpot( D, L, N );
    return c;
}

// emission + ambiante globale (une seule fois)
vec4 eclairageGlobal()
{
    return FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
}

void main( void )
{
    vec4 posCam = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * posCam;
    vec3 pos = posCam.xyz;

    // ===== vecteurs au sommet (repere camera) =====
    vec3 N = matrNormale * Normal;
    vec3 O = normalize( -pos );
    vec3 L0 = normalize( ( matrVisu * LightSource.position[0] ).xyz - pos );
    vec3 L1 = normalize( ( matrVisu * LightSource.position[1] ).xyz - pos );
    vec3 L2 = normalize( ( matrVisu * LightSource.position[2] ).xyz - pos );
    vec3 D0 = normalize( mat3( matrVisu ) * -LightSource.spotDirection[0] );
    vec3 D1 = normalize( mat3( matrVisu ) * -LightSource.spotDirection[1] );
    vec3 D2 = normalize( mat3( matrVisu ) * -LightSource.spotDirection[2] );

    // ===== illumination de Gouraud : calculee ici, interpolee ensuite =====
    vec4 c = eclairageGlobal();
    c += eclairerSource( 0, N, L0, O, D0 );
    c += eclairerSource( 1, N, L1, O, D1 );
    c += eclairerSource( 2, N, L2, O, D2 );
    AttribsOut.couleur = clamp( c, 0.0, 1.0 );

    // ===== texture qui glisse en s =====
    AttribsOut.texCoord = vec2( TexCoord.s - tempsGlissement, TexCoord.t );
}
