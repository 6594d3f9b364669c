// columnCollapse.geo: collapse of a water column (Martin & Moyce 1952).
//
// A column a wide and 2a high stands at the left wall of a closed tank
// L = 10a long and Ht = 4a high; a = 2.25 in = 0.05715 m as in the
// experiment (n^2 = 2).
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   the column, a x 2a, at the left wall
//   Physical Surface "air"     the rest of the tank (two-phase runs)
//   Physical Curve   "walls"   the closed tank outline
//
// Units: metres. Change the parameters here or from the command line,
// e.g.  gmsh -setnumber a 0.1 columnCollapse.geo
// Choose dx with a/dx an integer so the lattice fits the column exactly.

DefineConstant[
    a = {0.05715, Name "Parameters/column width a [m]"},
    nH = {2, Name "Parameters/column height / a"},
    nL = {10, Name "Parameters/tank length / a"},
    nT = {4, Name "Parameters/tank height / a"}
];
Hc = nH * a;   // column height [m]
L = nL * a;    // tank length [m]
Ht = nT * a;   // tank height [m]

Point(1) = {0, 0, 0};
Point(2) = {a, 0, 0};
Point(3) = {L, 0, 0};
Point(4) = {L, Ht, 0};
Point(5) = {0, Ht, 0};
Point(6) = {0, Hc, 0};
Point(7) = {a, Hc, 0};

Line(1) = {1, 2};   // bottom under the column
Line(2) = {2, 3};   // bottom, dry part
Line(3) = {3, 4};   // right wall
Line(4) = {4, 5};   // lid
Line(5) = {5, 6};   // left wall, dry
Line(6) = {6, 1};   // left wall, wetted
Line(7) = {2, 7};   // column front (inside the tank)
Line(8) = {7, 6};   // column top (inside the tank)

Curve Loop(1) = {1, 7, 8, 6};
Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, 5, -8, -7};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Curve("walls") = {1, 2, 3, 4, 5, 6};
