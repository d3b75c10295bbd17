#version 410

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

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in VS_OUT {
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} fs_in;

out vec4 FragColor;

const int NLUMI = 3;

// placage de relief simplifié (annexe D.2)
vec3 appliquerRelief( vec3 N, vec2 st )
{
    vec3 dN = normalize( ( texture( laTextureNorm, st ).rgb - 0.5 ) * 2.0 );
    return normalize( N + dN );
}

// facteur du spot (annexe D.3), L unitaire
float facteurSpot( int j, vec3 L )
{
    vec3 D = normalize( fs_in.spotDir[j] );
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
    // glissement en s : moins le temps => vers l'est
    vec2 st = fs_in.texCoord - vec2( tempsGlissement, 0.0 );
    vec4 texel = texture( laTextureCoul, st );
    if ( length( texel.rgb ) < 0.5 ) discard; // texel foncé => transparent

    vec3 N = normalize( fs_in.normale );
    if ( !gl_FrontFacing ) N = -N;        // face arrière vue par un trou
    if ( iTexNorm != 0 ) N = appliquerRelief( N, st );
    vec3 O = normalize( fs_in.obsVec );

    if ( afficheNormales ) { FragColor = vec4( 0.5 * N + 0.5, 1.0 ); return; }

    vec4 ambiant = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    vec4 diffus = vec4( 0.0 );
    vec4 speculaire = vec4( 0.0 );

    for ( int j = 0; j < NLUMI; j++ )
    {
        vec3 L = normalize( fs_in.lumiDir[j] );
        ambiant += FrontMaterial.ambient * LightSource.ambient[j];

        float NdotL = dot( N, L );
        if ( NdotL <= 0.0 ) continue; // lumière derrière la surface

        // le spot ne touche que la diffuse et la spéculaire
        float f = utiliseSpot ? facteurSpot( j, L ) : 1.0;

        diffus += f * FrontMaterial.diffuse * LightSource.diffuse[j] * NdotL;

        float s;
        if ( utiliseBlinn )
            s = dot( normalize( L + O ), N );   // Blinn
        else
            s = dot( reflect( -L, N ), O );     // Phong
        if ( s > 0.0 )
            speculaire += f * FrontMaterial.specular * LightSource.specular[j] * pow( s, FrontMaterial.shininess );
    }

    // la texture module ambiante + diffuse, la spéculaire reste blanche
    vec4 couleur = texel * clamp( ambiant + diffus, 0.0, 1.0 ) + speculaire;
    FragColor = clamp( couleur, 0.0, 1.0 );
}
