#version 410

/* Controle : niveaux de tessellation donnes par les deux uniformes. */

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in  vec2 tcSommet[];
out vec2 tcControle[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    tcControle[gl_InvocationID] = tcSommet[gl_InvocationID];

    if ( gl_InvocationID == 0 )
    {
        for ( int k = 0; k < 4; k++ ) gl_TessLevelOuter[k] = TessLevelOuter;
        for ( int k = 0; k < 2; k++ ) gl_TessLevelInner[k] = TessLevelInner;
    }
}
