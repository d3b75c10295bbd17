#version 410

// Nuanceur de tessellation d'évaluation : place chaque sommet généré

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;

uniform sampler2D laTextureHauteur; // l'image des hauteurs (unité 0)

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    float hauteur;  // la hauteur lue dans l'image, utilisée comme couleur
} AttribsOut;

// interpolation bilinéaire dans le patch
// les coins sont dans l'ordre : 0=(-h,-h) 1=(-h,+h) 2=(+h,-h) 3=(+h,+h) (en x,z)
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
    // position et coordonnées de texture du sommet généré
    vec4 pos = interpole( gl_in[0].gl_Position, gl_in[1].gl_Position,
                          gl_in[2].gl_Position, gl_in[3].gl_Position );
    vec2 texCoord = interpole( AttribsIn[0].texCoord, AttribsIn[1].texCoord,
                               AttribsIn[2].texCoord, AttribsIn[3].texCoord );

    // l'image est en noir et blanc : toutes les composantes sont identiques
    float h = texture( laTextureHauteur, texCoord ).r;

    // élever le sommet selon la hauteur (facteur 5)
    pos.y += 5.0 * h;

    // les transformations se font ici et non dans le nuanceur de sommets
    gl_Position = matrProj * matrVisu * matrModel * pos;

    AttribsOut.hauteur = h;
}
