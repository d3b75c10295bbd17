#version 410

layout(std140) uniform LightSourceParameters {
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

out Attribs {
    vec4 couleur;     // emission + ambiant + diffus
    vec4 speculaire;  // a part, pour ne pas le multiplier par la texture
    vec2 texCoord;
} AttribsOut;

struct Source {
    vec3 L;
    vec3 D;
    vec4 amb;
    vec4 diff;
    vec4 spec;
};

struct Terme {
    vec4 amb;
    vec4 diff;
    vec4 spec;
};

float facteurSpot(Source s)
{
    float cosGamma = dot(s.L, s.D);
    float cosDelta = cos(radians(LightSource.spotAngleOuverture));
    if (utiliseDirect) {
        float cosOuter = pow(cosDelta, 1.01 + LightSource.spotExponent / 2.0);
        return smoothstep(cosDelta, cosOuter, cosGamma);
    }
    return (cosGamma > cosDelta) ? pow(cosGamma, LightSource.spotExponent) : 0.0;
}

Terme eclairer(Source s, vec3 N, vec3 O)
{
    Terme t;
    t.amb  = FrontMaterial.ambient * s.amb;
    t.diff = vec4(0.0);
    t.spec = vec4(0.0);

    float NL = dot(N, s.L);
    if (NL > 0.0) {
        t.diff = FrontMaterial.diffuse * s.diff * NL;
        float x = utiliseBlinn ? dot(normalize(s.L + O), N) : dot(reflect(-s.L, N), O);
        if (x > 0.0)
            t.spec = FrontMaterial.specular * s.spec * pow(x, FrontMaterial.shininess);
    }

    float f = utiliseSpot ? facteurSpot(s) : 1.0;
    t.amb  *= f;
    t.diff *= f;
    t.spec *= f;
    return t;
}

void main()
{
    vec4 p = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * p;

    vec3 pos = p.xyz;
    vec3 N = normalize(matrNormale * Normal);
    vec3 O = normalize(-pos);

    Source src[3];
    for (int j = 0; j < 3; j++) {
        src[j].L    = normalize((matrVisu * LightSource.position[j]).xyz - pos);
        src[j].D    = normalize(mat3(matrVisu) * -LightSource.spotDirection[j]);
        src[j].amb  = LightSource.ambient[j];
        src[j].diff = LightSource.diffuse[j];
        src[j].spec = LightSource.specular[j];
    }

    vec4 c  = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient;
    vec4 sp = vec4(0.0);
    for (int j = 0; j < 3; j++) {
        Terme t = eclairer(src[j], N, O);
        c  += t.amb + t.diff;
        sp += t.spec;
    }

    AttribsOut.couleur    = c;
    AttribsOut.speculaire = sp;
    AttribsOut.texCoord   = TexCoord.st + vec2(tempsGlissement, 0.0);
}
