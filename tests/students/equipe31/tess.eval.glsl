#version 410

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D texHauteur;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    float hauteur;
} AttribsOut;

void main( void )
{
    // coins dans l'ordre du strip : 0 (-h,-h)  1 (-h,+h)  2 (+h,-h)  3 (+h,+h)
    vec2 uv = gl_TessCoord.xy;

    vec4 bord0 = mix( gl_in[0].gl_Position, gl_in[1].gl_Position, uv.x );
    vec4 bord1 = mix( gl_in[2].gl_Position, gl_in[3].gl_Position, uv.x );
    vec4 pos = mix( bord0, bord1, uv.y );

    vec2 tc0 = mix( AttribsIn[0].texCoord, AttribsIn[1].texCoord, uv.x );
    vec2 tc1 = mix( AttribsIn[2].texCoord, AttribsIn[3].texCoord, uv.x );
    vec2 tc = mix( tc0, tc1, uv.y );

    float h = texture( texHauteur, tc ).r;
    pos.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * pos;
    AttribsOut.hauteur = h;
}
