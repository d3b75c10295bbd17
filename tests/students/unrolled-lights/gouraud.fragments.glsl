#version 410
// Gouraud fragment shader: colours come interpolated from the vertices.

uniform sampler2D laTextureCoul;

in vec4 frontColor;
in vec4 specColor;
in vec2 uv;

out vec4 FragColor;

void main()
{
    vec4 texel = texture(laTextureCoul, uv);
    if (length(texel.rgb) < 0.5)
        discard;   // dark texels are see-through

    FragColor = clamp(texel * frontColor + specColor, 0.0, 1.0);
}
