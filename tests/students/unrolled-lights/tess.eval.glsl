#version 410
layout(quads, equal_spacing, ccw) in;

uniform mat4 matrModel;
uniform mat4 matrVisu;
uniform mat4 matrProj;
uniform sampler2D heightMap;

in vec2 uvEval[];
out vec2 uvFrag;

void main()
{
    float u = gl_TessCoord.x;
    float v = gl_TessCoord.y;

    // corners come as a strip: 0 (-x,-z) 1 (-x,+z) 2 (+x,-z) 3 (+x,+z)
    vec4 p = mix(mix(gl_in[0].gl_Position, gl_in[1].gl_Position, v),
                 mix(gl_in[2].gl_Position, gl_in[3].gl_Position, v), u);
    vec2 st = mix(mix(uvEval[0], uvEval[1], v),
                  mix(uvEval[2], uvEval[3], v), u);

    // height from the image (grey, so any channel), scaled by 5
    p.y += 5.0 * texture(heightMap, st).r;

    gl_Position = matrProj * matrVisu * matrModel * p;
    uvFrag = st;
}
