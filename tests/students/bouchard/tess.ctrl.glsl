#version 410

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec2 texCoord;
} AttribsOut[];

void main( void )
{
    // ===== copier le sommet de controle =====
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    AttribsOut[gl_InvocationID].texCoord = AttribsIn[gl_InvocationID].texCoord;

    // ===== niveaux de tessellation =====
    if ( gl_InvocationID == 0 )
    {
        gl_TessLevelOuter[0] = TessLevelOuter;
        gl_TessLevelOuter[1] = TessLevelOuter;
        gl_TessLevelOuter[2] = TessLevelOuter;
        gl_TessLevelOuter[3] = TessLevelOuter;
        gl_TessLevelInner[0] = TessLevelInner;
        gl_TessLevelInner[1] = TessLevelInner;
    }
}
