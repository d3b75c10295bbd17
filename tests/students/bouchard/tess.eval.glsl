#version 410

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D laTexture;   // carte des hauteurs

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec4 couleur;
} AttribsOut;

void main( void )
{
    // ===== interpolation bilineaire (coins : 0=(-,-) 1=(-,+) 2=(+,-) 3=(+,+) en x,z) =====
    float u = gl_TessCoord.x, v = gl_TessCoord.y;
    vec4 p = mix( mix( gl_in[0].gl_Position, gl_in[1].gl_Position, v ),
                  mix( gl_in[2].gl_Position, gl_in[3].gl_Position, v ), u );
    vec2 tc = mix( mix( AttribsIn[0].texCoord, AttribsIn[1].texCoord, v ),
                   mix( AttribsIn[2].texCoord, AttribsIn[3].texCoord, v ), u );

    // ===== hauteur : image en niveaux de gris, toutes les composantes egales =====
    float h = texture( laTexture, tc ).r;
    p.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * p;
    AttribsOut.couleur = vec4( h, h, h, 1.0 );
}
