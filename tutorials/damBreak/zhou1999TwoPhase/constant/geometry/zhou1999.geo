// zhou1999.geo: dam break against a vertical wall (Zhou et al. 1999).
//
// A water column Wc = 1.2 m wide and Hc = 0.6 m high at the left wall of a
// closed tank L = 3.22 m long and Ht = 1.8 m high; the column breaks at
// t = 0 and hits the right wall (pressure sensors there).
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   the column, Wc x Hc, at the left wall
//   Physical Surface "air"     the rest of the tank (two-phase runs)
//   Physical Curve   "walls"   the closed tank outline
//
// Units: metres. Change the parameters here or from the command line,
// e.g.  gmsh -setnumber Hc 0.3 zhou1999.geo
// Keep all sizes multiples of dx so the lattice fits exactly
// (dx = 0.02, 0.01 and 0.005 do).

DefineConstant[
    L = {3.22, Name "Parameters/tank length L [m]"},
    Ht = {1.8, Name "Parameters/tank height Ht [m]"},
    Wc = {1.2, Name "Parameters/column width Wc [m]"},
    Hc = {0.6, Name "Parameters/column height Hc [m]"}
];

Point(1) = {0, 0, 0};
Point(2) = {Wc, 0, 0};
Point(3) = {L, 0, 0};
Point(4) = {L, Ht, 0};
Point(5) = {0, Ht, 0};
Point(6) = {0, Hc, 0};
Point(7) = {Wc, Hc, 0};

Line(1) = {1, 2};   // bottom under the column
Line(2) = {2, 3};   // bottom, dry part
Line(3) = {3, 4};   // right wall (impact wall)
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
