#version 410

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D laTexture;   // carte des hauteurs (unité 0)

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec2 texCoord;
} AttribsOut;

void main( void )
{
    // coins du patch (ordre « strip ») : 0=(-,-) 1=(-,+) 2=(+,-) 3=(+,+) en (x,z)
    float u = gl_TessCoord.x;   // de x=-h à x=+h
    float v = gl_TessCoord.y;   // de z=-h à z=+h

    vec4 p = ( 1.0 - u ) * ( 1.0 - v ) * gl_in[0].gl_Position
           + ( 1.0 - u ) * v           * gl_in[1].gl_Position
           + u           * ( 1.0 - v ) * gl_in[2].gl_Position
           + u           * v           * gl_in[3].gl_Position;

    vec2 tc = ( 1.0 - u ) * ( 1.0 - v ) * AttribsIn[0].texCoord
            + ( 1.0 - u ) * v           * AttribsIn[1].texCoord
            + u           * ( 1.0 - v ) * AttribsIn[2].texCoord
            + u           * v           * AttribsIn[3].texCoord;

    // la hauteur (0 à 1) multipliée par 5 s'ajoute à y
    p.y += 5.0 * texture( laTexture, tc ).r;

    AttribsOut.texCoord = tc;
    gl_Position = matrProj * matrVisu * matrModel * p;
}
