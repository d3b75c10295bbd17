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
    vec4 couleur;
    vec3 normale;
    vec3 obsVec;
    vec3 lumiDir[3];
    vec3 spotDir[3];
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

float calculerSpot( in vec3 D, in vec3 L )
{
    float cosGamma = dot( L, D );
    float cosDelta = cos( radians( LightSource.spotAngleOuverture ) );
    float c = LightSource.spotExponent;
    if ( utiliseDirect )
    {
        float cosOuter = pow( cosDelta, 1.01 + c / 2.0 );
        return smoothstep( cosOuter, cosDelta, cosGamma );
    }
    else
    {
        if ( cosGamma > cosDelta ) return pow( cosGamma, c );
        return 0.0;
    }
}

void main()
{
    // glissement de la texture en s (la Terre tourne vers l'est)
    vec2 tc = AttribsIn.texCoord - vec2( tempsGlissement, 0.0 );

    vec4 texel = texture( laTextureCoul, tc );
    if ( length( texel.rgb ) < 0.5 ) discard;

    vec3 N = normalize( AttribsIn.normale );
    if ( iTexNorm != 0 )
    {
        // placage de relief
        vec3 dN = normalize( ( texture( laTextureNorm, tc ).rgb - 0.5 ) * 2.0 );
        N = normalize( N + dN );
    }
    vec3 O = normalize( AttribsIn.obsVec );

    vec4 coul = AttribsIn.couleur;   // ambiante, calculée dans le nuanceur de sommets
    for ( int i = 0; i < 3; i++ )
    {
        vec3 L = normalize( AttribsIn.lumiDir[i] );
        float NdotL = dot( N, L );
        if ( NdotL > 0.0 )
        {
            vec4 c = FrontMaterial.diffuse * LightSource.diffuse[i] * NdotL;

            float spec;
            if ( utiliseBlinn )
                spec = dot( normalize( L + O ), N );
            else
                spec = dot( reflect( -L, N ), O );
            if ( spec > 0.0 )
                c += FrontMaterial.specular * LightSource.specular[i] * pow( spec, FrontMaterial.shininess );

            if ( utiliseSpot )
                c *= calculerSpot( normalize( AttribsIn.spotDir[i] ), L );
            coul += c;
        }
    }

    FragColor = clamp( coul, 0.0, 1.0 ) * texel;
    //FragColor = vec4( N, 1 );
}
