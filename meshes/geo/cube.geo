// The unit cube, for `tents pitch` (3D). Its faces are axis-aligned planes through 0 and 1,
// so the nodes Gmsh puts on them keep the face's coordinate exactly and the mesh's measure
// is exactly 1. No physical groups: Gmsh then saves every element (points, lines, boundary
// triangles, tetrahedra), and tents keeps the tetrahedra. (With physical groups Gmsh saves
// only their elements: a Physical Surface without a Physical Volume leaves no tetrahedra.)
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
