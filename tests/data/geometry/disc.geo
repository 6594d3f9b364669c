// Disc of radius R centred at (xc, yc)
R = 0.5;
xc = 1.0;
yc = 2.0;
Point(1) = {xc, yc, 0};
Point(2) = {xc + R, yc, 0};
Point(3) = {xc, yc + R, 0};
Point(4) = {xc - R, yc, 0};
Point(5) = {xc, yc - R, 0};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Surface("disc") = {1};
Physical Curve("rim") = {1, 2, 3, 4};
