#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - terrain : nuanceur d'évaluation de la tessellation
// Interpolation 2D (bilinéaire) des coins, hauteur lue dans l'image × 5, puis les matrices.

layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D laTexture;   // l'image des hauteurs (unité 0)

in TCS_OUT
{
    vec2 texCoord;
} tes_in[];

out TES_OUT
{
    float hauteur;
} tes_out;

void main()
{
    float u = gl_TessCoord.x, v = gl_TessCoord.y;

    // poids bilinéaires ; coins dans l'ordre d'une bande : 0 (-x,-z) 1 (-x,+z) 2 (+x,-z) 3 (+x,+z)
    float w0 = ( 1.0 - u ) * ( 1.0 - v );
    float w1 = ( 1.0 - u ) * v;
    float w2 = u * ( 1.0 - v );
    float w3 = u * v;

    vec4 pos = w0 * gl_in[0].gl_Position + w1 * gl_in[1].gl_Position
             + w2 * gl_in[2].gl_Position + w3 * gl_in[3].gl_Position;
    vec2 tc = w0 * tes_in[0].texCoord + w1 * tes_in[1].texCoord
            + w2 * tes_in[2].texCoord + w3 * tes_in[3].texCoord;

    // image en noir et blanc : toutes les composantes sont égales, entre 0 et 1
    float h = texture( laTexture, tc ).x;
    pos.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * pos;   // les transformations : ici, pas au sommet
    tes_out.hauteur = h;
}
