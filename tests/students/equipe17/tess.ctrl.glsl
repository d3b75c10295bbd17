#version 410

// ----- Terrain : niveaux de tessellation -----

#define NB_SOMMETS_PATCH 4

layout(vertices = NB_SOMMETS_PATCH) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in  vec2 vCoordTex[];
out vec2 cCoordTex[];

void main( void )
{
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    cCoordTex[gl_InvocationID]          = vCoordTex[gl_InvocationID];

    if ( gl_InvocationID == 0 )
    {
        for ( int i = 0; i < 2; i++ ) gl_TessLevelInner[i] = TessLevelInner;
        for ( int i = 0; i < 4; i++ ) gl_TessLevelOuter[i] = TessLevelOuter;
    }
}
