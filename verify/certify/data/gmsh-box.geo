// The box [0,1]^2 x [0,1] as a space-time mesh of 2D x TIME (t is the third coordinate),
// tetrahedra of size about 0.25, unstructured: a mesh nobody pitched, for the certifier to
// judge honestly.  Regenerate with:  gmsh -3 gmsh-box.geo -o gmsh-box.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.CharacteristicLengthMin = 0.25;
Mesh.CharacteristicLengthMax = 0.25;
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
Mesh.RandomSeed = 1;
