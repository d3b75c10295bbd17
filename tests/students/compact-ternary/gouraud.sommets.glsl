#version 410

#define NB_LUMIERES 3

layout(std140) uniform LightSourceParameters {
    vec4 ambient[NB_LUMIERES], diffuse[NB_LUMIERES], specular[NB_LUMIERES];
    vec4 position[NB_LUMIERES];
    vec3 spotDirection[NB_LUMIERES];
    float spotExponent, spotAngleOuverture;
    float constantAttenuation, linearAttenuation, quadraticAttenuation;
} LightSource;

layout(std140) uniform MaterialParameters {
    vec4 emission, ambient, diffuse, specular;
    float shininess;
} FrontMaterial;

layout(std140) uniform LightModelParameters {
    vec4 ambient;
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif {
    int typeIllumination;
    bool utiliseSpot, utiliseBlinn, utiliseDirect, afficheNormales;
    float tempsGlissement;
    int iTexCoul, iTexNorm;
};

uniform mat4 matrModel, matrVisu, matrProj;
uniform mat3 matrNormale;

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec2 TexCoord;

out vec4 vCoul;
out vec2 vST;

// les trois termes d'une source
struct Terme { vec4 amb, dif, spe; };

// spot : OpenGL (cos^c dans le cône) ou Direct3D (smoothstep)
float spot( vec3 L, vec3 D )
{
    float cg = dot( L, D ), c = LightSource.spotExponent;
    float cosInner = cos( radians( LightSource.spotAngleOuverture ) );
    float cosOuter = pow( cosInner, 1.01 + c / 2.0 );
    return utiliseDirect ? smoothstep( cosInner, cosOuter, cg )
                         : ( cg > cosInner ? pow( cg, c ) : 0.0 );
}

// réflexion de la source j (N, L, O unitaires)
Terme reflexion( int j, vec3 N, vec3 L, vec3 O )
{
    float d = max( dot( N, L ), 0.0 );
    float s = utiliseBlinn ? dot( normalize( L + O ), N )  // Blinn
                           : dot( reflect( -L, N ), O );   // Phong
    return Terme( FrontMaterial.ambient * LightSource.ambient[j],
                  FrontMaterial.diffuse * LightSource.diffuse[j] * d,
                  ( d > 0.0 && s > 0.0 ) ? FrontMaterial.specular * LightSource.specular[j] * pow( s, FrontMaterial.shininess ) : vec4( 0.0 ) );
}

// somme d'une source, pondérée par le spot
vec4 contribution( int j, vec3 N, vec3 L, vec3 O, vec3 D )
{
    Terme t = reflexion( j, N, L, O );
    return ( utiliseSpot ? spot( L, D ) : 1.0 ) * ( t.amb + t.dif + t.spe );
}

void main()
{
    vec3 p = ( matrVisu * matrModel * Vertex ).xyz;
    gl_Position = matrProj * vec4( p, 1.0 );

    vec3 N = normalize( matrNormale * Normal ), O = normalize( -p );
    vCoul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int j = 0; j < NB_LUMIERES; ++j )
        vCoul += contribution( j, N, normalize( ( matrVisu * LightSource.position[j] ).xyz - p ), O,
                               normalize( mat3( matrVisu ) * -LightSource.spotDirection[j] ) );
    vST = TexCoord;
}
