// Tank W x H with a water layer of depth D (unit tests of solver/geometry)
W = 1.0;   // tank width [m]
H = 1.0;   // tank height [m]
D = 0.6;   // water depth [m]

Point(1) = {0, 0, 0};
Point(2) = {W, 0, 0};
Point(3) = {W, D, 0};
Point(4) = {W, H, 0};
Point(5) = {0, H, 0};
Point(6) = {0, D, 0};

Line(1) = {1, 2};   // bottom
Line(2) = {2, 3};   // right, below the surface
Line(3) = {3, 4};   // right, above
Line(4) = {4, 5};   // top
Line(5) = {5, 6};   // left, above
Line(6) = {6, 1};   // left, below
Line(7) = {6, 3};   // free surface

Curve Loop(1) = {1, 2, -7, 6};
Plane Surface(1) = {1};
Curve Loop(2) = {7, 3, 4, 5};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Curve("walls") = {1, 2, 3, 4, 5, 6};
Physical Curve("floor") = {1};
