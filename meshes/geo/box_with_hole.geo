// A box [0, 2] x [0, 1] x [0, 1] with a cylindrical hole of radius 0.25 through it along z,
// centred at (1, 0.5), for `tents pitch` (3D). The hole's wall is curved, so the measure is
// that of the polyhedron Gmsh makes, a little more than 2 - pi / 16; tents reports it
// exactly. No physical groups: Gmsh saves every element, tents keeps the tetrahedra.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 1};
Cylinder(2) = {1, 0.5, -0.5, 0, 0, 2, 0.25};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Mesh.MeshSizeMin = 0.25;
Mesh.MeshSizeMax = 0.25;
