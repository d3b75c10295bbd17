#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - terrain : nuanceur de contrôle de la tessellation
// Les niveaux viennent des touches « i k o l u j ».

layout(vertices = 4) out;

uniform float TessLevelInner;
uniform float TessLevelOuter;

in VS_OUT
{
    vec2 texCoord;
} tcs_in[];

out TCS_OUT
{
    vec2 texCoord;
} tcs_out[];

void main()
{
    // on recopie le sommet de contrôle (position et coordonnées de texture)
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    tcs_out[gl_InvocationID].texCoord = tcs_in[gl_InvocationID].texCoord;

    if ( gl_InvocationID == 0 )
    {
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = TessLevelInner;
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = TessLevelOuter;
    }
}
