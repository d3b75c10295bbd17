#version 410

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D texHauteur;

// coins du patch : 0 (-h,-h)  1 (-h,+h)  2 (+h,-h)  3 (+h,+h)
#define BILIN(a,b,c,d)  mix( mix( (a), (c), gl_TessCoord.x ), mix( (b), (d), gl_TessCoord.x ), gl_TessCoord.y )
#define ECHELLE         5.0

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    vec4 pos = BILIN( gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position, gl_in[3].gl_Position );
    vec2 tc  = BILIN( AttribsIn[0].texCoord, AttribsIn[1].texCoord, AttribsIn[2].texCoord, AttribsIn[3].texCoord );

    pos.y += ECHELLE * texture( texHauteur, tc ).r;

    gl_Position = matrProj * matrVisu * matrModel * pos;
    AttribsOut.texCoord = tc;
}
