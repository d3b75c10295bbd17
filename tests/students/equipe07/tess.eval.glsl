#version 410

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D textureDepl;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    float hauteur;
} AttribsOut;

// interpolation bilinéaire (les sommets sont donnés dans l'ordre d'un strip)
vec4 interpole( vec4 v0, vec4 v1, vec4 v2, vec4 v3 )
{
    // mix( x, y, f ) = x * (1-f) + y * f.
    vec4 v01 = mix( v0, v1, gl_TessCoord.x );
    vec4 v23 = mix( v2, v3, gl_TessCoord.x );
    return mix( v01, v23, gl_TessCoord.y );
}

void main( void )
{
    // position interpolée du sommet
    vec4 pos = interpole( gl_in[0].gl_Position, gl_in[1].gl_Position,
                          gl_in[2].gl_Position, gl_in[3].gl_Position );

    // coordonnées de texture du point dans le patch
    vec2 texCoord = gl_TessCoord.xy;

    // déplacement selon la hauteur lue dans l'image
    float h = texture( textureDepl, texCoord ).r;
    pos.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * pos;
    AttribsOut.hauteur = h;
}
