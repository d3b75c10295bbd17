#version 410
// ---------------------------------------------------------------------------
//  Gouraud shading -- fragment stage
//  The colour was computed at the vertices; here we only texture it.
// ---------------------------------------------------------------------------

uniform sampler2D laTextureCoul;

in VertexData {
    vec4 color;
    vec2 uv;
} fin;

out vec4 FragColor;

void main()
{
    vec4 albedo = texture(laTextureCoul, fin.uv);

    // dark texels become holes
    if (length(albedo.rgb) < 0.5)
        discard;

    FragColor = clamp(fin.color, 0.0, 1.0) * albedo;
}
