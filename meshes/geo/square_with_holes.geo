// The unit square with two square holes, for `tents pitch` (2D). Every edge is axis-aligned
// and every corner a short decimal that is a double, so the nodes Gmsh puts on the edges keep
// the edge's constant coordinate exactly and the mesh's measure is exactly 1 - 2 * (1/4)^2
// = 7/8. No physical groups: Gmsh then saves every element (points, boundary lines,
// triangles), and tents keeps the triangles.
h = 0.125;

Point(1) = {0, 0, 0, h};
Point(2) = {1, 0, 0, h};
Point(3) = {1, 1, 0, h};
Point(4) = {0, 1, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};

// Hole 1: [0.125, 0.375] x [0.125, 0.375].
Point(5) = {0.125, 0.125, 0, h / 2};
Point(6) = {0.375, 0.125, 0, h / 2};
Point(7) = {0.375, 0.375, 0, h / 2};
Point(8) = {0.125, 0.375, 0, h / 2};
Line(5) = {5, 6};
Line(6) = {6, 7};
Line(7) = {7, 8};
Line(8) = {8, 5};
Curve Loop(2) = {5, 6, 7, 8};

// Hole 2: [0.5, 0.75] x [0.5, 0.75].
Point(9) = {0.5, 0.5, 0, h / 2};
Point(10) = {0.75, 0.5, 0, h / 2};
Point(11) = {0.75, 0.75, 0, h / 2};
Point(12) = {0.5, 0.75, 0, h / 2};
Line(9) = {9, 10};
Line(10) = {10, 11};
Line(11) = {11, 12};
Line(12) = {12, 9};
Curve Loop(3) = {9, 10, 11, 12};

Plane Surface(1) = {1, 2, 3};
