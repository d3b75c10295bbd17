#version 410

// Terrain: bilinear interpolation of the corners and their texture
// coordinates, the height read from the heightmap at the interpolated
// coordinates and scaled by 5, then every matrix transform.

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D laTextureHauteur;

in Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    float hauteur; // the heightmap's value, in [0, 1]
} AttribsOut;

void main()
{
    // The corners come as a strip: 0 and 1 on one side, 2 and 3 on the other.
    vec2 uv = gl_TessCoord.xy;
    vec4 p = mix(mix(AttribsIn[0].position, AttribsIn[1].position, uv.x),
                 mix(AttribsIn[2].position, AttribsIn[3].position, uv.x), uv.y);
    vec2 st = mix(mix(AttribsIn[0].texCoord, AttribsIn[1].texCoord, uv.x),
                  mix(AttribsIn[2].texCoord, AttribsIn[3].texCoord, uv.x), uv.y);
    float h = texture(laTextureHauteur, st).r;
    p.y += 5.0 * h;
    gl_Position = matrProj * matrVisu * matrModel * p;
    AttribsOut.hauteur = h;
}
