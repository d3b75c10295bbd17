#version 410

layout( quads, equal_spacing, ccw ) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D heightmap;

in TCS_OUT {
    vec2 texCoord;
} tes_in[];

out TES_OUT {
    vec2 texCoord;
} tes_out;

void main()
{
    float u = gl_TessCoord.x;
    float v = gl_TessCoord.y;

    // poids bilinéaires des coins 0 (-,-), 1 (-,+), 2 (+,-), 3 (+,+)
    float w0 = ( 1.0 - u ) * ( 1.0 - v );
    float w1 = ( 1.0 - u ) * v;
    float w2 = u * ( 1.0 - v );
    float w3 = u * v;

    vec4 p = w0 * gl_in[0].gl_Position + w1 * gl_in[1].gl_Position
           + w2 * gl_in[2].gl_Position + w3 * gl_in[3].gl_Position;
    vec2 st = w0 * tes_in[0].texCoord + w1 * tes_in[1].texCoord
            + w2 * tes_in[2].texCoord + w3 * tes_in[3].texCoord;

    // déplacement vertical selon l'image des hauteurs
    p.y += 10.0 * texture( heightmap, st ).r;

    tes_out.texCoord = st;
    gl_Position = matrProj * matrVisu * matrModel * p;
}
