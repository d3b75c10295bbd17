#version 410

// ----- Terrain : position et hauteur de chaque sommet généré -----

#define ECHELLE_HAUTEUR 5.0
#define BILIN(a,b,c,d,u,v)  mix( mix( (a), (b), (v) ), mix( (c), (d), (v) ), (u) )

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D laHauteur;

in  vec2 cCoordTex[];
out vec2 eCoordTex;

void main( void )
{
    // coins : 0 = (-h,-h), 1 = (-h,+h), 2 = (+h,-h), 3 = (+h,+h)  -> u suit x, v suit z
    float u = gl_TessCoord.x;
    float v = gl_TessCoord.y;

    vec4 P = BILIN( gl_in[0].gl_Position, gl_in[1].gl_Position,
                    gl_in[2].gl_Position, gl_in[3].gl_Position, u, v );
    eCoordTex = BILIN( cCoordTex[0], cCoordTex[1], cCoordTex[2], cCoordTex[3], u, v );

    P.y += ECHELLE_HAUTEUR * texture( laHauteur, eCoordTex ).r;

    gl_Position = matrProj * matrVisu * matrModel * P;
}
