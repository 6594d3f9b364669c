// hydrostaticTank.geo: closed tank W x H with still water of depth D.
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   water layer W x D
//   Physical Surface "air"     the rest of the tank, W x (H - D)
//   Physical Curve   "walls"   the closed tank outline (bottom, sides, lid)
//
// Units: metres. Change the parameters here or from the command line,
// e.g.  gmsh -setnumber D 0.5 hydrostaticTank.geo
// Keep W, H and D multiples of the particle spacing dx, so the lattice of
// seedParticles fits the tank exactly.

DefineConstant[
    W = {1.0, Name "Parameters/tank width W [m]"},
    H = {1.0, Name "Parameters/tank height H [m]"},
    D = {0.6, Name "Parameters/water depth D [m]"}
];

Point(1) = {0, 0, 0};
Point(2) = {W, 0, 0};
Point(3) = {W, D, 0};
Point(4) = {W, H, 0};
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
