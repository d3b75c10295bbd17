#version 410

// ----- Terrain : les coins du patch passent tels quels (repère du modèle) -----

layout(location = 0) in vec4 Vertex;
layout(location = 8) in vec4 TexCoord;

out vec2 vCoordTex;

void main( void )
{
    gl_Position = Vertex;
    vCoordTex   = TexCoord.st;
}
