// Wedge (triangle) with its tip down: a body in the fluid (fluidSide outside)
B = 0.4;    // breadth [m]
T = 0.3;    // depth of the tip below the top [m]
Point(1) = {0, 0, 0};
Point(2) = {B, 0, 0};
Point(3) = {B / 2, -T, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Physical Surface("wedge") = {1};
Physical Curve("hull") = {1, 2, 3};
