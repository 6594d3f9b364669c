// gong2016LabWedge.geo: the laboratory wedge drop of Gong et al. (2016), Figs. 19-22
// (tutorials/wedgeEntry/gong2016Lab).
//
// An iron wedge, breadth B = 0.1 m, deadrise 30 deg (a solid triangle: 11.48 kg/m is
// 1.46e-3 m^2 of iron, the triangle's area is 1.44e-3 m^2), enters water D = 0.6 m deep
// in a closed tank W = 0.9 m wide and 0.975 m high (the paper's computational tank: the
// 1.8 m laboratory tank cut down to 0.975 m). The origin is the still surface at the
// tank's centre: the tank spans -W/2 <= x <= W/2, -D <= y <= Ha with Ha = 0.975 - D =
// 0.375 m of air above the water. The wedge's apex is at (0, a), a >= 0 (default 0: the
// apex on the still surface, the moment of impact), its chines at (+-B/2, a + hw),
// hw = (B/2) tan(beta).
//
// Physical names (used by system/seedDict and system/boundaryDict):
//   Physical Surface "water"   the water, W x D
//   Physical Surface "air"     the air, W x Ha, minus the wedge (seedParticles fills
//                              surfaces by the even-odd rule: no air inside the wedge;
//                              air fills the gaps between the faces and the surface)
//   Physical Curve   "walls"   the closed tank (bottom, right wall, lid, left wall)
//   Physical Curve   "wedge"   the wedge: closed triangle
//
// Units: metres, degrees. Parameters from the command line (gmsh -setnumber a 0.02 ...)
// or from a file that sets them and then includes this one. Keep W/2, D and Ha
// multiples of dx (0.005, 0.0025 and the paper's 0.00125 do).

DefineConstant[
    W = {0.9, Name "Parameters/tank width W [m]"},
    D = {0.6, Name "Parameters/water depth D [m]"},
    Ha = {0.375, Name "Parameters/air height above the still surface Ha [m]"},
    B = {0.1, Name "Parameters/wedge breadth B [m]"},
    beta = {30, Name "Parameters/deadrise beta [deg]"},
    a = {0, Name "Parameters/apex height above the still surface a [m]"}
];
hw = 0.5 * B * Tan(beta * Pi / 180);   // wedge height, apex to chines (0.02887 m)

// tank corners and the still surface's ends
Point(1) = {-W / 2, -D, 0};
Point(2) = {W / 2, -D, 0};
Point(3) = {W / 2, 0, 0};
Point(4) = {W / 2, Ha, 0};
Point(5) = {-W / 2, Ha, 0};
Point(6) = {-W / 2, 0, 0};

Line(1) = {1, 2};   // bottom
Line(2) = {2, 3};   // right wall, wetted
Line(3) = {3, 4};   // right wall, in the air
Line(4) = {4, 5};   // lid
Line(5) = {5, 6};   // left wall, in the air
Line(6) = {6, 1};   // left wall, wetted
// the still surface (split at the apex when the apex touches it)
Point(11) = {0, a, 0};     // the wedge's apex
If (a > 0)
    Line(7) = {3, 6};
    Curve Loop(1) = {1, 2, 7, 6};
    Curve Loop(3) = {3, 4, 5, -7};
Else
    Line(7) = {3, 11};
    Line(8) = {11, 6};
    Curve Loop(1) = {1, 2, 7, 8, 6};
    Curve Loop(3) = {3, 4, 5, -8, -7};
EndIf
Plane Surface(1) = {1};

// wedge
Point(12) = {B / 2, a + hw, 0};
Point(13) = {-B / 2, a + hw, 0};
Line(11) = {11, 12};   // right face
Line(12) = {12, 13};   // top
Line(13) = {13, 11};   // left face
Curve Loop(2) = {11, 12, 13};

// air above the surface, the wedge cut out
Plane Surface(2) = {3, 2};

Physical Surface("water") = {1};
Physical Surface("air") = {2};
Physical Curve("walls") = {1, 2, 3, 4, 5, 6};
Physical Curve("wedge") = {11, 12, 13};
