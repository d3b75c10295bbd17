#version 410

// Gouraud: the colour computed at the vertices, interpolated, times the
// colour texture; dark texels are discarded (Part 2).

layout(std140) uniform LightModelParameters
{
    vec4 ambient;
    bool twoSide;
} LightModel;

layout(std140) uniform varsUnif
{
    int typeIllumination;
    bool utiliseSpot;
    bool utiliseBlinn;
    bool utiliseDirect;
    bool afficheNormales;
    float tempsGlissement;
    int iTexCoul;
    int iTexNorm;
};

uniform sampler2D laTextureCoul;

in Attribs {
    vec4 couleur;
    vec4 couleurDos;
    vec2 texCoord;
} AttribsIn;

out vec4 FragColor;

void main()
{
    vec4 coul = LightModel.twoSide && !gl_FrontFacing ? AttribsIn.couleurDos : AttribsIn.couleur;
    if (iTexCoul != 0 && !afficheNormales)
    {
        // Subtracting the offset moves the picture towards +s: eastwards
        // on the sphere, as the Earth turns.
        vec4 texel = texture(laTextureCoul, AttribsIn.texCoord - vec2(tempsGlissement, 0.0));
        if (length(texel.rgb) < 0.5)
            discard;
        coul *= texel;
    }
    FragColor = coul;
}
