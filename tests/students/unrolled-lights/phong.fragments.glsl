#version 410
// Phong fragment shader: per-pixel lighting, 3 lights, bump mapping.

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

in vec3 normalCam;
in vec3 viewDir;
in vec3 lightDir0;
in vec3 lightDir1;
in vec3 lightDir2;
in vec3 spotAxis0;
in vec3 spotAxis1;
in vec3 spotAxis2;
in vec2 uv;

out vec4 FragColor;

void main()
{
    vec4 texel = texture(laTextureCoul, uv);
    if (length(texel.rgb) < 0.5)
        discard;   // dark texels are see-through

    // normal, with the bump map's perturbation when a normal texture is on
    vec3 N = normalize(normalCam);
    vec3 dN = normalize((texture(laTextureNorm, uv).rgb - 0.5) * 2.0);
    N = (iTexNorm != 0) ? normalize(N + dN) : N;

    vec3 V = normalize(viewDir);
    vec3 L0 = normalize(lightDir0);
    vec3 L1 = normalize(lightDir1);
    vec3 L2 = normalize(lightDir2);

    // spot cone
    float cosDelta = cos(radians(LightSource.spotAngleOuverture));
    float cosOuter = pow(cosDelta, 1.01 + LightSource.spotExponent / 2.0);
    float cg0 = dot(L0, normalize(spotAxis0));
    float cg1 = dot(L1, normalize(spotAxis1));
    float cg2 = dot(L2, normalize(spotAxis2));
    float spot0 = !utiliseSpot ? 1.0 : utiliseDirect ? smoothstep(cosOuter, cosDelta, cg0) : (cg0 > cosDelta ? pow(cg0, LightSource.spotExponent) : 0.0);
    float spot1 = !utiliseSpot ? 1.0 : utiliseDirect ? smoothstep(cosOuter, cosDelta, cg1) : (cg1 > cosDelta ? pow(cg1, LightSource.spotExponent) : 0.0);
    float spot2 = !utiliseSpot ? 1.0 : utiliseDirect ? smoothstep(cosOuter, cosDelta, cg2) : (cg2 > cosDelta ? pow(cg2, LightSource.spotExponent) : 0.0);

    // diffuse (lambert)
    float nl0 = max(dot(N, L0), 0.0);
    float nl1 = max(dot(N, L1), 0.0);
    float nl2 = max(dot(N, L2), 0.0);

    // specular: blinn = half vector . N, phong = R . V
    float s0 = utiliseBlinn ? dot(normalize(L0 + V), N) : dot(reflect(-L0, N), V);
    float s1 = utiliseBlinn ? dot(normalize(L1 + V), N) : dot(reflect(-L1, N), V);
    float s2 = utiliseBlinn ? dot(normalize(L2 + V), N) : dot(reflect(-L2, N), V);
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

    // texture colours ambient + diffuse, the highlight stays white
    FragColor = afficheNormales ? vec4(N * 0.5 + 0.5, 1.0) : clamp(texel * (amb + diff) + spec, 0.0, 1.0);
}
