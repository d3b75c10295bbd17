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

void main()
{
    gl_Position = matrProj * matrVisu * matrModel * Vertex;
    vec3 pos = vec3( matrVisu * matrModel * Vertex );

    vec3 N = normalize( matrNormale * Normal );
    vec3 O = normalize( -pos );

    // ambiante : emission + ambiante globale + ambiante de chaque source
    vec4 coul = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    for ( int i = 0; i < 3; i++ )
        coul += FrontMaterial.ambient * LightSource.ambient[i];

    // (copié du nuanceur de fragments de Phong)
    for ( int i = 0; i < 3; i++ )
    {
        vec3 L = normalize( vec3( matrVisu * LightSource.position[i] ) - pos );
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

            coul += c;
        }
    }

    AttribsOut.couleur = clamp( coul, 0.0, 1.0 );
    AttribsOut.texCoord = TexCoord.st;
}
