#version 410
// ---------------------------------------------------------------------------
//  Phong shading -- vertex stage
//  Only the geometry is prepared here; the vectors are interpolated and the
//  lighting is evaluated per fragment.
// ---------------------------------------------------------------------------

#define NUM_LIGHTS 3

layout(std140) uniform LightSourceParameters {
    vec4  ambient[NUM_LIGHTS];
    vec4  diffuse[NUM_LIGHTS];
    vec4  specular[NUM_LIGHTS];
    vec4  position[NUM_LIGHTS];
    vec3  spotDirection[NUM_LIGHTS];
    float spotExponent;
    float spotAngleOuverture;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
} LightSource;

layout(std140) uniform varsUnif {
    int   typeIllumination;
    bool  utiliseSpot;
    bool  utiliseBlinn;
    bool  utiliseDirect;
    bool  afficheNormales;
    float tempsGlissement;
    int   iTexCoul;
    int   iTexNorm;
};

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform mat3 matrNormale;

layout(location = 0) in vec4 Vertex;
layout(location = 2) in vec3 Normal;
layout(location = 8) in vec4 TexCoord;

out VertexData {
    vec3 normal;                // eye space, NOT unit length
    vec3 toEye;                 // O
    vec3 toLight[NUM_LIGHTS];   // L for each light
    vec2 uv;
} vout;

void main()
{
    vec4 eyePos = matrVisu * matrModel * Vertex;
    gl_Position = matrProj * eyePos;

    vout.normal = matrNormale * Normal;
    vout.toEye  = -eyePos.xyz;
    for (int i = 0; i < NUM_LIGHTS; ++i)
        vout.toLight[i] = (matrVisu * LightSource.position[i]).xyz - eyePos.xyz;

    // scroll along s: with the sphere's mapping, "- time" turns the Earth eastwards
    vout.uv = TexCoord.st - vec2(tempsGlissement, 0.0);
}
