// boxObstacle.geo: a dam break hitting a box on the floor, the set-up of Koshizuka,
// Tamako & Oka (1995) as it is commonly reproduced: a water column L x 2L
// (L = 0.146 m) at the left wall of a closed tank 4L long, a box B x Hb
// (0.024 m x 0.048 m) standing on the floor in the middle of the tank.
//
// The box is drawn as a user draws an obstacle: its own closed outline, the
// bottom face lying on the tank's floor (makeBoundaryParticles settles the
// faces that touch: no wall particles look into the floor).
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   the column, L x 2L, at the left wall
//   Physical Surface "air"     the rest of the tank around the box (two-phase runs)
//   Physical Curve   "walls"   the closed tank outline
//   Physical Curve   "box"     the closed box outline
//
// Units: metres. Choose dx with L/dx an integer so the lattice fits the column.

DefineConstant[
    L = {0.146, Name "Parameters/column width L [m]"},
    B = {0.024, Name "Parameters/box width B [m]"},
    Hb = {0.048, Name "Parameters/box height Hb [m]"}
];
Lt = 4 * L;        // tank length [m]
Ht = 3 * L;        // tank height [m]
x0 = 2 * L - B / 2; // the box's upstream face [m]

// tank
Point(1) = {0, 0, 0};
Point(2) = {Lt, 0, 0};
Point(3) = {Lt, Ht, 0};
Point(4) = {0, Ht, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};

// box
Point(11) = {x0, 0, 0};
Point(12) = {x0 + B, 0, 0};
Point(13) = {x0 + B, Hb, 0};
Point(14) = {x0, Hb, 0};
Line(11) = {11, 12};
Line(12) = {12, 13};
Line(13) = {13, 14};
Line(14) = {14, 11};

// the water column and the air around it and the box
Point(21) = {L, 0, 0};
Point(22) = {L, 2 * L, 0};
Point(23) = {0, 2 * L, 0};
Line(21) = {1, 21};
Line(22) = {21, 22};
Line(23) = {22, 23};
Line(24) = {23, 1};
Curve Loop(1) = {21, 22, 23, 24};
Plane Surface(1) = {1};

Line(31) = {21, 11};
Line(32) = {12, 2};
Line(33) = {3, 4};
Line(34) = {4, 23};
Curve Loop(2) = {31, -14, -13, -12, 32, 2, 33, 34, -23, -22};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Curve("walls") = {1, 2, 3, 4};
Physical Curve("box") = {11, 12, 13, 14};
