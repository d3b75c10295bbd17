// The depth pass of a mesh whose dark texels are discarded: it samples
// the colour texture, discards the dark texels and writes depth only
// (colour writes are off). main.frag then shades, without discarding,
// the fragments whose depth equals the stored one, so each visible pixel
// is shaded once.

#include "lighting.glsl"
#include "texels.glsl"

#define ATTRIBS in
#include "attribs.glsl"

void main()
{
    if (ITEXCOUL != 0)
    {
        vec4 texelCoul = texture(laTextureCoul, glisser(Attribs_texCoord));
        if (JETER_FONCES && estFonce(texelCoul))
            discard;
    }
}
