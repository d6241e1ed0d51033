// The unit ball (OpenCASCADE sphere), for `tents pitch` (3D). Its boundary is curved, so the
// mesh's measure is that of the polyhedron Gmsh makes, a little less than 4 pi / 3; tents
// reports it exactly. No physical groups: Gmsh saves every element, tents keeps the
// tetrahedra.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Mesh.MeshSizeMin = 0.3;
Mesh.MeshSizeMax = 0.3;
