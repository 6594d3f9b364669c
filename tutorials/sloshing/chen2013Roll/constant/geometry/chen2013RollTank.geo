// chen2013RollTank.geo: the Chen et al. (2013) roll tank of Gong et al. (2016), Fig. 6:
// B = 1 m wide, H = 1 m high, still water d = 0.3 m deep, rolled about the centre of
// the bottom (0.5, 0). Pressure sensor on the left wall 0.2 m above the bottom corner.
// First natural period T1 = 1.3189 s (omega1 = 4.7638 rad/s).
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   still water B x d (0 <= y <= d)
//   Physical Surface "air"     the rest of the tank, B x (H - d), for two-phase runs
//   Physical Curve   "walls"   the closed tank outline (bottom, sides, lid)
//
// Units: metres. Keep B, H and d multiples of the particle spacing dx.

DefineConstant[
    B = {1.0, Name "Parameters/tank breadth B [m]"},
    H = {1.0, Name "Parameters/tank height H [m]"},
    d = {0.3, Name "Parameters/water depth d [m]"}
];

Point(1) = {0, 0, 0};
Point(2) = {B, 0, 0};
Point(3) = {B, d, 0};
Point(4) = {B, H, 0};
Point(5) = {0, H, 0};
Point(6) = {0, d, 0};

Line(1) = {1, 2};   // bottom
Line(2) = {2, 3};   // right wall, wetted at rest
Line(3) = {3, 4};   // right wall, dry at rest
Line(4) = {4, 5};   // lid
Line(5) = {5, 6};   // left wall, dry at rest
Line(6) = {6, 1};   // left wall, wetted at rest (the sensor at y = 0.2)
Line(7) = {6, 3};   // still free surface (inside the tank, not a wall)

Curve Loop(1) = {1, 2, -7, 6};
Plane Surface(1) = {1};
Curve Loop(2) = {7, 3, 4, 5};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Curve("walls") = {1, 2, 3, 4, 5, 6};
