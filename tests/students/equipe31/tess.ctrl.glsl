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
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    AttribsOut[gl_InvocationID].texCoord = AttribsIn[gl_InvocationID].texCoord;

    if ( gl_InvocationID == 0 )
    {
        gl_TessLevelInner = float[2]( TessLevelInner, TessLevelInner );
        gl_TessLevelOuter = float[4]( TessLevelOuter, TessLevelOuter, TessLevelOuter, TessLevelOuter );
    }
}
