// zhao1996Wedge.geo: a wedge entering still water (tutorials/wedgeEntry/zhao1996).
//
// The "Oger et al. (2006)" case of Gong et al. (2016): a 30 deg deadrise wedge of
// breadth 0.5 m (Zhao, Faltinsen & Aarsnes 1996) with its apex on the still water
// surface at the centre of an open tank W = 6.0 m long, water D = 4.0 m deep. The
// origin is the apex: the still surface is y = 0, the tank spans -W/2 <= x <= W/2,
// -D <= y <= Hw. The tank has no lid (the jets fly up; the solver's domain box in
// system/sphSchemes must hold them). For the two-phase runs an air box Wa x Ha sits
// on the water around the wedge's path, with the wedge cut out of it.
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   the water, W x D
//   Physical Surface "air"     the air box, Wa x Ha on the surface, minus the wedge
//                              (and minus the gaps under its faces: airUnderWedge)
//   Physical Curve   "walls"   the tank: left wall (top to bottom), bottom, right
//                              wall (bottom to top): open, the water on its left
//   Physical Curve   "wedge"   the wedge: closed triangle, apex (0, 0), chines at
//                              (+-B/2, hw), hw = (B/2) tan(beta)
//
// Units: metres, degrees. Change the parameters on the command line
// (gmsh -setnumber W 2 zhao1996Wedge.geo) or from a file that sets them and then
// includes this one (W = 2; D = 1; Include "zhao1996Wedge.geo";): DefineConstant
// keeps a value already set. Keep W/2, D, Hw, Wa/2 and Ha multiples of dx, so
// that the lattice fits the tank and the air box exactly (dx = 0.02 and 0.01 do).

DefineConstant[
    W = {6.0, Name "Parameters/tank length W [m]"},
    D = {4.0, Name "Parameters/water depth D [m]"},
    Hw = {1.0, Name "Parameters/wall height above the surface Hw [m]"},
    B = {0.5, Name "Parameters/wedge breadth B [m]"},
    beta = {30, Name "Parameters/deadrise beta [deg]"},
    Wa = {1.5, Name "Parameters/air box width Wa [m]"},
    Ha = {0.6, Name "Parameters/air box height Ha [m]"},
    airUnderWedge = {0, Name "Parameters/air also under the wedge's faces (0 or 1)"}
];
hw = 0.5 * B * Tan(beta * Pi / 180);   // wedge height, apex to chines (0.1443 m)

// tank
Point(1) = {-W / 2, Hw, 0};
Point(2) = {-W / 2, 0, 0};
Point(3) = {-W / 2, -D, 0};
Point(4) = {W / 2, -D, 0};
Point(5) = {W / 2, 0, 0};
Point(6) = {W / 2, Hw, 0};
// the still surface, split where the air box and the apex meet it
Point(7) = {-Wa / 2, 0, 0};
Point(8) = {0, 0, 0};          // the apex
Point(9) = {Wa / 2, 0, 0};

Line(1) = {1, 2};   // left wall, above the water
Line(2) = {2, 3};   // left wall, wetted
Line(3) = {3, 4};   // bottom
Line(4) = {4, 5};   // right wall, wetted
Line(5) = {5, 6};   // right wall, above the water
Line(6) = {2, 7};   // surface (inside the tank)
Line(7) = {7, 8};
Line(8) = {8, 9};
Line(9) = {9, 5};

Curve Loop(1) = {2, 3, 4, -9, -8, -7, -6};
Plane Surface(1) = {1};

// wedge: apex on the surface
Point(11) = {B / 2, hw, 0};
Point(12) = {-B / 2, hw, 0};
Line(11) = {8, 11};    // right face
Line(12) = {11, 12};   // top
Line(13) = {12, 8};    // left face
Curve Loop(2) = {11, 12, 13};

// air box on the surface around the wedge. airUnderWedge 0 (default): the box minus the
// rectangle |x| < B/2, 0 < y < hw, so the gaps between the wedge's faces and the still
// surface stay empty: at dx = 0.02 the air there is one particle layer between a face and
// the water near the apex, which the wedge has to push out before it touches the water;
// measured (dx 0.02, 2 x 1 m tank): with air there the wedge loses 0.07 m/s in the first
// 5 ms, with the gaps empty 0.15 m/s as without air (wedgeEntry/zhao1996/Allrun header).
// airUnderWedge 1: the whole box with the wedge cut out (the hole touches the box at the
// apex; seedParticles fills surfaces by the even-odd rule, so no air is seeded inside).
Point(21) = {Wa / 2, Ha, 0};
Point(22) = {-Wa / 2, Ha, 0};
Line(21) = {9, 21};
Line(22) = {21, 22};
Line(23) = {22, 7};
If (airUnderWedge)
    Curve Loop(3) = {7, 8, 21, 22, 23};
    Plane Surface(2) = {3, 2};
Else
    Point(31) = {B / 2, 0, 0};
    Point(32) = {-B / 2, 0, 0};
    Line(31) = {7, 32};     // surface, left of the wedge
    Line(32) = {32, 12};    // up to the left chine
    Line(34) = {11, 31};    // down from the right chine (the wedge's top, -12, in between)
    Line(35) = {31, 9};     // surface, right of the wedge
    Curve Loop(3) = {31, 32, -12, 34, 35, 21, 22, 23};
    Plane Surface(2) = {3};
EndIf

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Curve("walls") = {1, 2, 3, 4, 5};
Physical Curve("wedge") = {11, 12, 13};
