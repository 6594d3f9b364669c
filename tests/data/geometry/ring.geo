// Annulus: a plane surface with a hole (inner radius Ri, outer Ro)
Ri = 0.2;
Ro = 0.5;
Point(1) = {0, 0, 0};
Point(2) = {Ro, 0, 0};
Point(3) = {-Ro, 0, 0};
Point(4) = {Ri, 0, 0};
Point(5) = {-Ri, 0, 0};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 2};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 4};
Curve Loop(1) = {1, 2};
Curve Loop(2) = {3, 4};
Plane Surface(1) = {1, 2};
Physical Surface("ring") = {1};
