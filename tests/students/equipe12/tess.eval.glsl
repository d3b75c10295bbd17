#version 410

// Les 4 coins arrivent dans l'ordre d'un GL_TRIANGLE_STRIP :
//   1 ---- 3
//   |      |
//   0 ---- 2
layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D textureHauteur;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec2 texCoord;
} AttribsOut;

const float ECHELLE_HAUTEUR = 5.0;

vec4 bilineaire( vec4 p0, vec4 p1, vec4 p2, vec4 p3 )
{
    return mix( mix( p0, p1, gl_TessCoord.x ), mix( p2, p3, gl_TessCoord.x ), gl_TessCoord.y );
}

vec2 bilineaire( vec2 p0, vec2 p1, vec2 p2, vec2 p3 )
{
    return mix( mix( p0, p1, gl_TessCoord.x ), mix( p2, p3, gl_TessCoord.x ), gl_TessCoord.y );
}

void main( void )
{
    vec4 pos = bilineaire( gl_in[0].gl_Position, gl_in[1].gl_Position,
                           gl_in[2].gl_Position, gl_in[3].gl_Position );
    vec2 tc = bilineaire( AttribsIn[0].texCoord, AttribsIn[1].texCoord,
                          AttribsIn[2].texCoord, AttribsIn[3].texCoord );

    pos.y += ECHELLE_HAUTEUR * texture( textureHauteur, tc ).r;

    gl_Position = matrProj * matrVisu * matrModel * pos;
    AttribsOut.texCoord = tc;
}
