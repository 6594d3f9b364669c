// tankWithBox.geo: the hydrostatic tank (1.0 x 1.0 m, water 0.6 m deep) with a
// closed box obstacle B x Hb standing on the floor at x0 .. x0 + B, drawn as a
// user draws it: its own closed outline, the bottom face lying on the tank's
// floor (tests/regression/boxOnFloor.sh, tests/cli/makeBoundaryParticles.sh).
//
// Physical names:
//   Physical Surface "water"     the water around the box (the box cut out)
//   Physical Surface "air"       the rest of the tank
//   Physical Surface "waterOver" the water layer drawn over the box (not cut out:
//                                makeBoundaryParticles must refuse it)
//   Physical Curve   "walls"     the closed tank outline
//   Physical Curve   "box"       the closed box outline (bottom on the floor)

DefineConstant[
    W = {1.0, Name "Parameters/tank width W [m]"},
    H = {1.0, Name "Parameters/tank height H [m]"},
    D = {0.6, Name "Parameters/water depth D [m]"},
    x0 = {0.4, Name "Parameters/box left face x0 [m]"},
    B = {0.2, Name "Parameters/box width B [m]"},
    Hb = {0.2, Name "Parameters/box height Hb [m]"}
];

// tank
Point(1) = {0, 0, 0};
Point(2) = {W, 0, 0};
Point(3) = {W, H, 0};
Point(4) = {0, H, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};

// box: its own closed outline
Point(11) = {x0, 0, 0};
Point(12) = {x0 + B, 0, 0};
Point(13) = {x0 + B, Hb, 0};
Point(14) = {x0, Hb, 0};
Line(11) = {11, 12};
Line(12) = {12, 13};
Line(13) = {13, 14};
Line(14) = {14, 11};

// water around the box, air above
Point(21) = {0, 0, 0};
Point(22) = {x0, 0, 0};
Point(23) = {x0, Hb, 0};
Point(24) = {x0 + B, Hb, 0};
Point(25) = {x0 + B, 0, 0};
Point(26) = {W, 0, 0};
Point(27) = {W, D, 0};
Point(28) = {0, D, 0};
Line(21) = {21, 22};
Line(22) = {22, 23};
Line(23) = {23, 24};
Line(24) = {24, 25};
Line(25) = {25, 26};
Line(26) = {26, 27};
Line(27) = {27, 28};
Line(28) = {28, 21};
Curve Loop(1) = {21, 22, 23, 24, 25, 26, 27, 28};
Plane Surface(1) = {1};

Point(31) = {W, H, 0};
Point(32) = {0, H, 0};
Line(31) = {27, 31};
Line(32) = {31, 32};
Line(33) = {32, 28};
Curve Loop(2) = {-27, 31, 32, 33};
Plane Surface(2) = {2};

Point(41) = {0, 0, 0};
Point(42) = {W, 0, 0};
Point(43) = {W, D, 0};
Point(44) = {0, D, 0};
Line(41) = {41, 42};
Line(42) = {42, 43};
Line(43) = {43, 44};
Line(44) = {44, 41};
Curve Loop(3) = {41, 42, 43, 44};
Plane Surface(3) = {3};

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Surface("waterOver") = {3};
Physical Curve("walls") = {1, 2, 3, 4};
Physical Curve("box") = {11, 12, 13, 14};
