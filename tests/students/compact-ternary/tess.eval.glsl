#version 410

layout(quads) in;

uniform mat4 matrModel, matrVisu, matrProj;
uniform sampler2D hauteurs;

in vec2 cST[];
out float eH;

// bilinéaire sur les coins 0,1,2,3 (ordre de la bande)
#define BILIN( a, b, c, d ) mix( mix( a, c, gl_TessCoord.x ), mix( b, d, gl_TessCoord.x ), gl_TessCoord.y )

void main()
{
    vec4 p = BILIN( gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position, gl_in[3].gl_Position );
    eH = texture( hauteurs, BILIN( cST[0], cST[1], cST[2], cST[3] ) ).r;
    gl_Position = matrProj * matrVisu * matrModel * ( p + vec4( 0.0, 5.0 * eH, 0.0, 0.0 ) );
}
