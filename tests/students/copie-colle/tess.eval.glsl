#version 410

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D hauteurs;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec4 couleur;
} AttribsOut;

void main()
{
    float u = gl_TessCoord.x, v = gl_TessCoord.y;

    // interpolation 2D (coins 0,1,2,3 du patch)
    vec4 p = mix( mix( gl_in[0].gl_Position, gl_in[2].gl_Position, u ),
                  mix( gl_in[1].gl_Position, gl_in[3].gl_Position, u ), v );
    vec2 tc = mix( mix( AttribsIn[0].texCoord, AttribsIn[2].texCoord, u ),
                   mix( AttribsIn[1].texCoord, AttribsIn[3].texCoord, u ), v );

    float h = texture( hauteurs, tc ).x;
    p.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * p;
    AttribsOut.couleur = vec4( h, h, h, 1.0 );
}
