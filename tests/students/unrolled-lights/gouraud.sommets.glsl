#version 410
// Gouraud: all the lighting is done here, per vertex.
// 3 lights, written out one by one (light 0 = red-ish, 1, 2).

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

out vec4 frontColor;   // emission + ambient + diffuse (gets multiplied by the texture)
out vec4 specColor;    // specular part (added after the texture)
out vec2 uv;

void main()
{
    vec4 posCam4 = matrVisu * matrModel * Vertex;
    vec3 posCam = posCam4.xyz;
    gl_Position = matrProj * posCam4;

    vec3 N = normalize(matrNormale * Normal);
    vec3 V = normalize(-posCam);

    // directions towards the lights (camera space)
    vec3 L0 = normalize((matrVisu * LightSource.position[0]).xyz - posCam);
    vec3 L1 = normalize((matrVisu * LightSource.position[1]).xyz - posCam);
    vec3 L2 = normalize((matrVisu * LightSource.position[2]).xyz - posCam);

    // spot cone
    float cosDelta = cos(radians(LightSource.spotAngleOuverture));
    float cosOuter = pow(cosDelta, 1.01 + LightSource.spotExponent / 2.0);
    float cg0 = dot(L0, normalize(mat3(matrVisu) * -LightSource.spotDirection[0]));
    float cg1 = dot(L1, normalize(mat3(matrVisu) * -LightSource.spotDirection[1]));
    float cg2 = dot(L2, normalize(mat3(matrVisu) * -LightSource.spotDirection[2]));
    float spot0 = !utiliseSpot ? 1.0 : utiliseDirect ? smoothstep(cosOuter, cosDelta, cg0) : (cg0 > cosDelta ? pow(cg0, LightSource.spotExponent) : 0.0);
    float spot1 = !utiliseSpot ? 1.0 : utiliseDirect ? smoothstep(cosOuter, cosDelta, cg1) : (cg1 > cosDelta ? pow(cg1, LightSource.spotExponent) : 0.0);
    float spot2 = !utiliseSpot ? 1.0 : utiliseDirect ? smoothstep(cosOuter, cosDelta, cg2) : (cg2 > cosDelta ? pow(cg2, LightSource.spotExponent) : 0.0);

    // diffuse (lambert)
    float nl0 = max(dot(N, L0), 0.0);
    float nl1 = max(dot(N, L1), 0.0);
    float nl2 = max(dot(N, L2), 0.0);

    // specular: blinn = half vector . N, phong = R . V
    float s0 = utiliseBlinn ? dot(L0 + V, N) : dot(reflect(-L0, N), V);
    float s1 = utiliseBlinn ? dot(L1 + V, N) : dot(reflect(-L1, N), V);
    float s2 = utiliseBlinn ? dot(L2 + V, N) : dot(reflect(-L2, N), V);
    s0 = (nl0 > 0.0 && s0 > 0.0) ? pow(s0, FrontMaterial.shininess) : 0.0;
    s1 = (nl1 > 0.0 && s1 > 0.0) ? pow(s1, FrontMaterial.shininess) : 0.0;
    s2 = (nl2 > 0.0 && s2 > 0.0) ? pow(s2, FrontMaterial.shininess) : 0.0;

    vec4 amb = FrontMaterial.emission + FrontMaterial.ambient * LightModel.ambient
             + FrontMaterial.ambient * (spot0 * LightSource.ambient[0] + spot1 * LightSource.ambient[1] + spot2 * LightSource.ambient[2]);
    vec4 diff = FrontMaterial.diffuse * (spot0 * nl0 * LightSource.diffuse[0]
                                       + spot1 * nl1 * LightSource.diffuse[1]
                                       + spot2 * nl2 * LightSource.diffuse[2]);
    vec4 spec = FrontMaterial.specular * (spot0 * s0 * LightSource.specular[0]
                                        + spot1 * s1 * LightSource.specular[1]
                                        + spot2 * s2 * LightSource.specular[2]);

    frontColor = afficheNormales ? vec4(N * 0.5 + 0.5, 1.0) : amb + diff;
    specColor = afficheNormales ? vec4(0.0) : spec;

    // texture slides along s with time
    uv = vec2(TexCoord.s + tempsGlissement, TexCoord.t);
}
