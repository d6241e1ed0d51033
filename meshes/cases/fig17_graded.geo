// The unit square graded toward its left edge, for the fig17-graded-gmsh case
// (docs/paper-cases.md): the mesh size grows linearly from h_min on x = 0 to h_max at
// distance 0.5 (a Distance and a Threshold field). Corners are doubles, so the measure is
// exactly 1. No physical groups (Gmsh saves every element; tents keeps the triangles).
h_min = 0.02;
h_max = 0.2;

Point(1) = {0, 0, 0, h_min};
Point(2) = {1, 0, 0, h_max};
Point(3) = {1, 1, 0, h_max};
Point(4) = {0, 1, 0, h_min};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Field[1] = Distance;
Field[1].CurvesList = {4};
Field[1].NumPointsPerCurve = 100;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_min;
Field[2].SizeMax = h_max;
Field[2].DistMin = 0;
Field[2].DistMax = 0.5;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
