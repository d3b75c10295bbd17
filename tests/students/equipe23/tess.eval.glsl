#version 410

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D laTexture;   // la carte de hauteurs (unité 0)

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    float hauteur;
} AttribsOut;

void main( void )
{
    // poids bilinéaires des 4 coins (donnés dans l'ordre du strip 0,1,2,3)
    float u = gl_TessCoord.x, v = gl_TessCoord.y;
    float w0 = (1.0-u)*(1.0-v), w1 = u*(1.0-v), w2 = (1.0-u)*v, w3 = u*v;

    vec4 pos = w0*gl_in[0].gl_Position + w1*gl_in[1].gl_Position
             + w2*gl_in[2].gl_Position + w3*gl_in[3].gl_Position;
    vec2 tc = w0*AttribsIn[0].texCoord + w1*AttribsIn[1].texCoord
            + w2*AttribsIn[2].texCoord + w3*AttribsIn[3].texCoord;

    float h = texture( laTexture, tc ).r;
    pos.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * pos;
    AttribsOut.hauteur = h;
}
