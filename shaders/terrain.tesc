// Tessellation levels of each terrain patch. By default they are the
// uniforms TessLevelInner/TessLevelOuter (keys i k o l u j). With
// distance LOD, each edge's level comes from the distance between the eye
// and the edge's midpoint: two patches sharing an edge compute the same
// value from the same two corners, so the terrain has no cracks.

#include "lighting.glsl"

layout(vertices = 4) out;

in Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsIn[];

out Attribs {
    vec4 position;
    vec2 texCoord;
} AttribsOut[];

uniform bool lodDistance;
uniform vec3 positionOeil; // world space

// Levels below 1 would discard the patch; the driver clamps above its maximum.
float niveau(float n)
{
    return max(n, 1.0);
}

float niveauArete(int a, int b)
{
    vec3 milieu = 0.5 * (AttribsIn[a].position.xyz + AttribsIn[b].position.xyz);
    vec3 m = (matrModel * vec4(milieu, 1.0)).xyz;
    float d = max(distance(m, positionOeil), 1e-3);
    // The uniform level applies at distance LUEUR_LOD_DISTANCE (defined
    // by lueur, from terrain_layout.rs); farther edges get fewer.
    return niveau(TessLevelOuter * LUEUR_LOD_DISTANCE / d);
}

void main()
{
    AttribsOut[gl_InvocationID].position = AttribsIn[gl_InvocationID].position;
    AttribsOut[gl_InvocationID].texCoord = AttribsIn[gl_InvocationID].texCoord;
    if (gl_InvocationID == 0)
    {
        if (lodDistance)
        {
            // Corners: 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1) in (s, t).
            gl_TessLevelOuter[0] = niveauArete(3, 0); // edge s = 0
            gl_TessLevelOuter[1] = niveauArete(0, 1); // edge t = 0
            gl_TessLevelOuter[2] = niveauArete(1, 2); // edge s = 1
            gl_TessLevelOuter[3] = niveauArete(2, 3); // edge t = 1
            float interne = max(max(gl_TessLevelOuter[0], gl_TessLevelOuter[1]),
                                max(gl_TessLevelOuter[2], gl_TessLevelOuter[3]));
            gl_TessLevelInner[0] = interne;
            gl_TessLevelInner[1] = interne;
        }
        else
        {
            gl_TessLevelInner[0] = niveau(TessLevelInner);
            gl_TessLevelInner[1] = niveau(TessLevelInner);
            gl_TessLevelOuter[0] = niveau(TessLevelOuter);
            gl_TessLevelOuter[1] = niveau(TessLevelOuter);
            gl_TessLevelOuter[2] = niveau(TessLevelOuter);
            gl_TessLevelOuter[3] = niveau(TessLevelOuter);
        }
    }
}
