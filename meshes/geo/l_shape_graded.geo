// The L-shape [-1, 1]^2 minus the quadrant (0, 1] x [-1, 0), graded toward the re-entrant
// corner at the origin: the mesh size grows linearly from h_min there to h_max at distance
// 1 (a Distance and a Threshold field). Edges are axis-aligned with double corners, so the
// measure is exactly 3. No physical groups (Gmsh then saves every element; tents keeps the
// triangles).
h_min = 0.02;
h_max = 0.2;

Point(1) = {0, 0, 0, h_min};
Point(2) = {0, -1, 0, h_max};
Point(3) = {-1, -1, 0, h_max};
Point(4) = {-1, 1, 0, h_max};
Point(5) = {1, 1, 0, h_max};
Point(6) = {1, 0, 0, h_max};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};

Field[1] = Distance;
Field[1].PointsList = {1};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_min;
Field[2].SizeMax = h_max;
Field[2].DistMin = 0;
Field[2].DistMax = 1;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
