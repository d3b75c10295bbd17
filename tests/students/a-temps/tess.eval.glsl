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

// interpolation bilinéaire entre les 4 sommets du patch (ordre 0,1,2,3 d'un « strip »)
vec4 interpole( vec4 v0, vec4 v1, vec4 v2, vec4 v3 )
{
    vec4 v01 = mix( v0, v1, gl_TessCoord.x );
    vec4 v23 = mix( v2, v3, gl_TessCoord.x );
    return mix( v01, v23, gl_TessCoord.y );
}
vec2 interpole( vec2 v0, vec2 v1, vec2 v2, vec2 v3 )
{
    vec2 v01 = mix( v0, v1, gl_TessCoord.x );
    vec2 v23 = mix( v2, v3, gl_TessCoord.x );
    return mix( v01, v23, gl_TessCoord.y );
}

void main( void )
{
    vec4 pos = interpole( gl_in[0].gl_Position, gl_in[1].gl_Position,
                          gl_in[2].gl_Position, gl_in[3].gl_Position );
    vec2 tc = interpole( AttribsIn[0].texCoord, AttribsIn[1].texCoord,
                         AttribsIn[2].texCoord, AttribsIn[3].texCoord );

    // la hauteur est dans l'image (noir et blanc : toutes les composantes sont égales)
    float h = texture( laTextureHauteur, tc ).r;
    pos.y += 5.0 * h;

    AttribsOut.hauteur = h;

    gl_Position = matrProj * matrVisu * matrModel * pos;
}
