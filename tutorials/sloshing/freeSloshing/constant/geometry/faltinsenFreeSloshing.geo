// faltinsenFreeSloshing.geo: the Faltinsen et al. (2000) tank, L = 1.73 m long,
// 1.05 m high, water depth D = 0.6 m, with the free surface displaced in the
// first linear sloshing mode, eta(x) = a cos(pi x / L), for free-sloshing tests
// (period T1 = 2 pi / sqrt(g k tanh(k D)), k = pi / L: 1.6678 s).
//
// Physical names:
//   Physical Surface "water"   the water under eta(x)
//   Physical Curve   "walls"   the closed tank outline
// Units: metres.

DefineConstant[
    L = {1.73, Name "Parameters/tank length L [m]"},
    H = {1.05, Name "Parameters/tank height H [m]"},
    D = {0.6, Name "Parameters/mean water depth D [m]"},
    a = {0.04, Name "Parameters/mode-1 amplitude a [m]"},
    N = {40, Name "Parameters/points on the free surface"}
];

Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, H, 0};
Point(4) = {0, H, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Physical Curve("walls") = {1, 2, 3, 4};

// water: bottom, right side up to eta(L), the cosine surface back to x = 0, left side
Point(10) = {0, 0, 0};
Point(11) = {L, 0, 0};
For i In {0:N}
    x = L * (N - i) / N;
    Point(100 + i) = {x, D + a * Cos(Pi * x / L), 0};
EndFor
Line(10) = {10, 11};
Line(11) = {11, 100};
surf[] = {};
For i In {0:N-1}
    surf[] += newl;
    Line(newl) = {100 + i, 101 + i};
EndFor
Line(9) = {100 + N, 10};
Curve Loop(2) = {10, 11, surf[], 9};
Plane Surface(1) = {2};
Physical Surface("water") = {1};
