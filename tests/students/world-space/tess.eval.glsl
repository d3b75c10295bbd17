#version 410

/* Evaluation : interpolation 2D du patch, hauteur lue dans l'image, transformations. */

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D texHauteur;

in  vec2 tcControle[];
out float hauteur;

/* Interpolation bilineaire ; les coins sont dans l'ordre d'une bande :
 * c0 (u=0,v=0)  c1 (u=0,v=1)  c2 (u=1,v=0)  c3 (u=1,v=1) */
vec4 bilineaire( vec4 c0, vec4 c1, vec4 c2, vec4 c3, vec2 uv )
{
    vec4 bas  = mix( c0, c2, uv.x );
    vec4 haut = mix( c1, c3, uv.x );
    return mix( bas, haut, uv.y );
}

void main()
{
    vec2 uv = gl_TessCoord.xy;

    vec4 pos = bilineaire( gl_in[0].gl_Position, gl_in[1].gl_Position,
                           gl_in[2].gl_Position, gl_in[3].gl_Position, uv );
    vec2 tc  = bilineaire( vec4( tcControle[0], 0.0, 0.0 ), vec4( tcControle[1], 0.0, 0.0 ),
                           vec4( tcControle[2], 0.0, 0.0 ), vec4( tcControle[3], 0.0, 0.0 ), uv ).xy;

    /* image en tons de gris : la composante verte vaut les autres */
    hauteur = texture( texHauteur, tc ).g;
    pos.y += 5.0 * hauteur;

    gl_Position = matrProj * matrVisu * matrModel * pos;
}
