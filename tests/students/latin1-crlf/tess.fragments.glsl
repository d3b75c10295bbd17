#version 410

// Auteur : François Côté (matricule 2xxxxxx), session d'hiver
// TP3 INF2705 - terrain : nuanceur de fragments
// La couleur est la hauteur (de l'image de base), en tons de gris : noir = creux, blanc = sommet élevé.

in TES_OUT
{
    float hauteur;
} fs_in;

out vec4 FragColor;

void main()
{
    FragColor = vec4( fs_in.hauteur, fs_in.hauteur, fs_in.hauteur, 1.0 );
}
