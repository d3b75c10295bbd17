#version 410

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D laTextureHauteur;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    float hauteur;
} AttribsOut;

void main( void )
{
    // interpolation bilinéaire de la position (les sommets 0,1,2,3 sont dans l'ordre d'une bande)
    vec4 p0 = mix( gl_in[0].gl_Position, gl_in[2].gl_Position, gl_TessCoord.x );
    vec4 p1 = mix( gl_in[1].gl_Position, gl_in[3].gl_Position, gl_TessCoord.x );
    vec4 pos = mix( p0, p1, gl_TessCoord.y );

    // interpolation bilinéaire des coordonnées de texture, de la même façon
    vec2 t0 = mix( AttribsIn[0].texCoord, AttribsIn[2].texCoord, gl_TessCoord.x );
    vec2 t1 = mix( AttribsIn[1].texCoord, AttribsIn[3].texCoord, gl_TessCoord.x );
    vec2 texCoord = mix( t0, t1, gl_TessCoord.y );

    // la hauteur lue dans l'image (toutes les composantes sont identiques)
    float h = texture( laTextureHauteur, texCoord ).r;
    pos.y += 5.0 * h;

    // transformation standard du sommet
    gl_Position = matrProj * matrVisu * matrModel * pos;

    AttribsOut.hauteur = h;
}
