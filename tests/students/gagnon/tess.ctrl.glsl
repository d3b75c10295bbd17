#version 410

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

#define NIVEAU_INT  TessLevelInner
#define NIVEAU_EXT  TessLevelInner
#define ID          gl_InvocationID

in Attribs {
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec2 texCoord;
} AttribsOut[];

void main( void )
{
    gl_out[ID].gl_Position = gl_in[ID].gl_Position;
    AttribsOut[ID].texCoord = AttribsIn[ID].texCoord;

    if ( ID == 0 )
    {
        gl_TessLevelInner[0] = NIVEAU_INT;
        gl_TessLevelInner[1] = NIVEAU_INT;
        gl_TessLevelOuter[0] = NIVEAU_EXT;
        gl_TessLevelOuter[1] = NIVEAU_EXT;
        gl_TessLevelOuter[2] = NIVEAU_EXT;
        gl_TessLevelOuter[3] = NIVEAU_EXT;
    }
}
