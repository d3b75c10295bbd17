// Terrain evaluation: bilinear interpolation of the patch's corners and
// texture coordinates, then the height from the heightmap, then every
// matrix transform (the vertex shader does none).

#include "lighting.glsl"

layout(quads, equal_spacing, ccw) in;

in Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec3 pos;        // camera space
    vec3 normale;    // camera space
    vec2 texCoord;
    float hauteur;   // the heightmap's value, in [0, 1]
} AttribsOut;

uniform sampler2D laTextureHauteur;
uniform float hauteurEchelle; // the course uses 5

float hauteurA(vec2 st)
{
    return textureLod(laTextureHauteur, st, 0.0).r;
}

void main()
{
    vec2 uv = gl_TessCoord.xy;
    // Corners: 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1).
    vec4 p = mix(mix(AttribsIn[0].position, AttribsIn[1].position, uv.x),
                 mix(AttribsIn[3].position, AttribsIn[2].position, uv.x), uv.y);
    vec2 st = mix(mix(AttribsIn[0].texCoord, AttribsIn[1].texCoord, uv.x),
                  mix(AttribsIn[3].texCoord, AttribsIn[2].texCoord, uv.x), uv.y);
    float h = hauteurA(st);
    p.y += hauteurEchelle * h;

    // Normal from central differences of the heightmap, for lit terrain.
    vec2 texel = 1.0 / vec2(textureSize(laTextureHauteur, 0));
    vec3 a = AttribsIn[0].position.xyz, b = AttribsIn[1].position.xyz, d = AttribsIn[3].position.xyz;
    vec2 etendue = vec2(length(b - a), length(d - a)) / max(abs(AttribsIn[2].texCoord - AttribsIn[0].texCoord), vec2(1e-6));
    float dhds = (hauteurA(st + vec2(texel.x, 0.0)) - hauteurA(st - vec2(texel.x, 0.0))) * hauteurEchelle / (2.0 * texel.x * etendue.x);
    float dhdt = (hauteurA(st + vec2(0.0, texel.y)) - hauteurA(st - vec2(0.0, texel.y))) * hauteurEchelle / (2.0 * texel.y * etendue.y);
    // s runs along +x, t along -z.
    vec3 n = normaliserOu(vec3(-dhds, 1.0, dhdt), vec3(0.0, 1.0, 0.0));

    vec4 posVisu = matrVisu * matrModel * p;
    gl_Position = matrProj * posVisu;
    AttribsOut.pos = posVisu.xyz;
    AttribsOut.normale = matrNormale * n;
    AttribsOut.texCoord = st;
    AttribsOut.hauteur = h;
}
