#version 410

uniform sampler2D laTextureCoul;

in Attribs {
    vec4 couleur;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    // couleur de Gouraud (interpolee) modulee par la texture
    vec4 texel = texture( laTextureCoul, AttribsIn.texCoord );
    FragColor = AttribsIn.couleur * texel;
}
