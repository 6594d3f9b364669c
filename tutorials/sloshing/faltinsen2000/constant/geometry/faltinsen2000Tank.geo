// faltinsen2000Tank.geo: the sloshing tank of Faltinsen et al. (2000) as used by
// Gong et al. (2016, Fig. 2): L = 1.73 m long, H = 1.05 m high, still water
// D = 0.6 m deep, closed by a lid. The tank at t = 0 (the prescribed surge of
// constant/motionProperties moves it by X(t) - X(0)).
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   water layer L x D
//   Physical Surface "air"     the rest of the tank, L x (H - D)
//   Physical Curve   "walls"   the closed tank outline (bottom, sides, lid)
//
// Units: metres. L, H and D are multiples of dx = 0.01 and 0.005 (the paper's
// spacings); with dx = 0.02 L is 86.5 dx: centre the lattice with
// seedDict latticeOrigin (0.005 0), which leaves 0.75 dx to each side wall.

DefineConstant[
    L = {1.73, Name "Parameters/tank length L [m]"},
    H = {1.05, Name "Parameters/tank height H [m]"},
    D = {0.6, Name "Parameters/water depth D [m]"}
];

Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, D, 0};
Point(4) = {L, H, 0};
Point(5) = {0, H, 0};
Point(6) = {0, D, 0};

Line(1) = {1, 2};   // bottom
Line(2) = {2, 3};   // right wall, wetted
Line(3) = {3, 4};   // right wall, dry
Line(4) = {4, 5};   // lid
Line(5) = {5, 6};   // left wall, dry
Line(6) = {6, 1};   // left wall, wetted
Line(7) = {6, 3};   // free surface (inside the tank, not a wall)

Curve Loop(1) = {1, 2, -7, 6};
Plane Surface(1) = {1};
Curve Loop(2) = {7, 3, 4, 5};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Curve("walls") = {1, 2, 3, 4, 5, 6};
