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

uniform sampler2D laTextureCoul;
uniform sampler2D laTextureNorm;

in Attribs {
    vec3 N;
    vec3 O;
    vec3 L[3];
    vec3 D[3];
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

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
    vec3 N = normalize(AttribsIn.N);
    vec3 O = normalize(AttribsIn.O);

    if (iTexNorm != 0) {
        vec3 dN = normalize((texture(laTextureNorm, AttribsIn.texCoord).rgb - 0.5) * 2.0);
        N = normalize(N + dN);
    }

    Source src[3];
    for (int j = 0; j < 3; j++) {
        src[j].L    = normalize(AttribsIn.L[j]);
        src[j].D    = normalize(AttribsIn.D[j]);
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

    vec4 texel = texture(laTextureCoul, AttribsIn.texCoord);
    if (length(texel.rgb) < 0.5)
        discard;

    FragColor = clamp(texel * c + sp, 0.0, 1.0);
    if (afficheNormales)
        FragColor = vec4(0.5 * N + 0.5, 1.0);
}
