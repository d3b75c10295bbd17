#version 410

layout(quads) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D texHauteur;

in vec2 tes_tc[];
out float h;

void main()
{
    float u = gl_TessCoord.x;
    float v = gl_TessCoord.y;

    // poids bilineaires des 4 coins (0:-x-z 1:-x+z 2:+x-z 3:+x+z)
    float w0 = (1.0 - u) * (1.0 - v);
    float w1 = (1.0 - u) * v;
    float w2 = u * (1.0 - v);
    float w3 = u * v;

    vec4 P = w0 * gl_in[0].gl_Position + w1 * gl_in[1].gl_Position
           + w2 * gl_in[2].gl_Position + w3 * gl_in[3].gl_Position;
    vec2 t = w0 * tes_tc[0] + w1 * tes_tc[1] + w2 * tes_tc[2] + w3 * tes_tc[3];

    h = texture(texHauteur, t).r;
    P.y += 5.0 * h;

    gl_Position = matrProj * matrVisu * matrModel * P;
}
