#version 410

uniform sampler2D laTextureCoul;

in Attribs {
    vec3 couleurDiffuse;
    vec3 couleurSpeculaire;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main( void )
{
    vec3 texel = texture( laTextureCoul, AttribsIn.texCoord ).rgb;
    if ( length( texel ) < 0.5 ) discard;

    vec3 c = texel * AttribsIn.couleurDiffuse + AttribsIn.couleurSpeculaire;
    FragColor = vec4( clamp( c, 0.0, 1.0 ), 1.0 );
}
