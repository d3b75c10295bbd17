// The cost floor (the bench's, `--floor`): a lit mesh's colour texel,
// slid as main.frag slides it, and nothing else: no lighting, no normal
// texture, no discard. With main.vert, the same vertices, rasterised and
// textured as lueur draws them; the varyings this stage does not read are
// dropped at link time.

#include "lighting.glsl"
#include "texels.glsl"

#define ATTRIBS in
#include "attribs.glsl"

layout(location = 0) out vec4 FragColor;

void main()
{
    FragColor = sortie(texture(laTextureCoul, glisser(Attribs_texCoord)));
}
