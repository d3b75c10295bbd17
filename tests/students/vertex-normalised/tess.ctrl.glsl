#version 410

layout( vertices = 4 ) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in VS_OUT {
    vec2 texCoord;
} tcs_in[];

out TCS_OUT {
    vec2 texCoord;
} tcs_out[];

void main()
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    tcs_out[gl_InvocationID].texCoord = tcs_in[gl_InvocationID].texCoord;

    if ( gl_InvocationID == 0 )
    {
        for ( int i = 0; i < 2; i++ ) gl_TessLevelInner[i] = TessLevelInner;
        for ( int i = 0; i < 4; i++ ) gl_TessLevelOuter[i] = TessLevelOuter;
    }
}
