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

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in Attribs {
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir0, lumiDir1, lumiDir2;
    vec3 spotDir0, spotDir1, spotDir2;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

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
    // ===== texel de couleur ; texel fonce = transparent =====
    vec4 texel = texture( laTextureCoul, AttribsIn.texCoord );
    if ( length( texel.rgb ) < 0.5 ) discard;

    // ===== vecteurs au fragment (renormalises apres interpolation) =====
    vec3 N = normalize( AttribsIn.normale );
    vec3 O = normalize( AttribsIn.obsVec );
    vec3 L0 = normalize( AttribsIn.lumiDir0 );
    vec3 L1 = normalize( AttribsIn.lumiDir1 );
    vec3 L2 = normalize( AttribsIn.lumiDir2 );
    vec3 D0 = normalize( AttribsIn.spotDir0 );
    vec3 D1 = normalize( AttribsIn.spotDir1 );
    vec3 D2 = normalize( AttribsIn.spotDir2 );

    // ===== placage de relief (annexe D.2) =====
    if ( iTexNorm != 0 )
    {
        vec3 couleurN = texture( laTextureNorm, AttribsIn.texCoord ).rgb;
        vec3 dN = normalize( ( couleurN - 0.5 ) * 2.0 );
        N = normalize( N + dN );
    }

    // ===== illumination de Phong : la meme fonction, mais par fragment =====
    vec4 c = eclairageGlobal();
    c += eclairerSource( 0, N, L0, O, D0 );
    c += eclairerSource( 1, N, L1, O, D1 );
    c += eclairerSource( 2, N, L2, O, D2 );

    FragColor = clamp( c, 0.0, 1.0 ) * texel;
}
