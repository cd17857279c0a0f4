// A quarter of a 0.4 m x 0.4 m plate, 3 mm thick, with flat-bar stiffeners 40 mm x 4 mm on its
// dry side in both directions, for -scene plate_charge (the charge's axis on x = 0, y = 0, the
// symmetry planes). The plate lies at z = 1.5 mm: half its thickness above the wetted face z = 0.
//   under_stiffener = 0: stiffeners on x = 0.1 and y = 0.1 (panels 0.2 m wide; the charge at the
//                        middle of the central panel);
//   under_stiffener = 1: stiffeners on x = 0 and y = 0.1 (the charge under the one on x = 0, which
//                        lies on the symmetry plane: the part stiffener_half, half its thickness).
// Joints share nodes: the stiffeners are extruded from the plate's lines. Quads only.
//   gmsh -2 -format msh22 -setnumber under_stiffener 0 stiffened_plate.geo -o mid_panel.msh
DefineConstant[ under_stiffener = {0, Name "under_stiffener"} ];
DefineConstant[ cell = {0.005, Name "cell"} ];       // cell size [m]
DefineConstant[ height = {0.04, Name "height"} ];    // stiffener height [m]
half = 0.2;                                          // the quarter's side [m]
z0 = 0.0015;                                         // the plate's mid-surface

xs[] = {0, 0.1, half};
If (under_stiffener)
  xs[] = {0, half};
EndIf
ys[] = {0, 0.1, half};
nx = #xs[];
ny = #ys[];

// Points p(i, j) of the plate's grid.
For j In {0 : ny - 1}
  For i In {0 : nx - 1}
    pt[j * nx + i] = newp;
    Point(pt[j * nx + i]) = {xs[i], ys[j], z0};
  EndFor
EndFor
// Lines along x, hx(i, j) from p(i, j) to p(i + 1, j); along y, hy(i, j) from p(i, j) to p(i, j + 1).
For j In {0 : ny - 1}
  For i In {0 : nx - 2}
    hx[j * nx + i] = newl;
    Line(hx[j * nx + i]) = {pt[j * nx + i], pt[j * nx + i + 1]};
    Transfinite Curve{hx[j * nx + i]} = Round((xs[i + 1] - xs[i]) / cell) + 1;
  EndFor
EndFor
For j In {0 : ny - 2}
  For i In {0 : nx - 1}
    hy[j * nx + i] = newl;
    Line(hy[j * nx + i]) = {pt[j * nx + i], pt[(j + 1) * nx + i]};
    Transfinite Curve{hy[j * nx + i]} = Round((ys[j + 1] - ys[j]) / cell) + 1;
  EndFor
EndFor
plate[] = {};
For j In {0 : ny - 2}
  For i In {0 : nx - 2}
    loop = newll;
    Curve Loop(loop) = {hx[j * nx + i], hy[j * nx + i + 1], -hx[(j + 1) * nx + i], -hy[j * nx + i]};
    s = news;
    Plane Surface(s) = {loop};
    Transfinite Surface{s};
    Recombine Surface{s};
    plate[] += {s};
  EndFor
EndFor

// The stiffeners: the plate's interior lines (and, under_stiffener, those on x = 0) extruded
// upwards in one command, so that crossing stiffeners share their vertical joint line.
base[] = {};
half_base[] = {};
For j In {0 : ny - 2}
  For i In {0 : nx - 1}
    If (xs[i] > 0 && xs[i] < half)
      base[] += {hy[j * nx + i]};
    EndIf
    If (xs[i] == 0 && under_stiffener)
      half_base[] += {hy[j * nx + i]};
    EndIf
  EndFor
EndFor
For j In {0 : ny - 1}
  If (ys[j] > 0 && ys[j] < half)
    For i In {0 : nx - 2}
      base[] += {hx[j * nx + i]};
    EndFor
  EndIf
EndFor
all_base[] = {base[], half_base[]};
layers = Round(height / cell);
out[] = Extrude {0, 0, height} { Curve{all_base[]}; Layers{layers}; Recombine; };
// Extrude returns, per curve: the top curve, the surface, then the two side curves.
stiffener[] = {};
stiffener_half[] = {};
For k In {0 : #all_base[] - 1}
  If (k < #base[])
    stiffener[] += {out[4 * k + 1]};
  Else
    stiffener_half[] += {out[4 * k + 1]};
  EndIf
EndFor

Physical Surface("plate") = {plate[]};
Physical Surface("stiffener") = {stiffener[]};
If (under_stiffener)
  Physical Surface("stiffener_half") = {stiffener_half[]};
EndIf
// Boundary sets: every curve on x = 0, y = 0 (symmetry), x = half, y = half (clamped).
eps = 1e-6;
Physical Curve("xmin") = Curve In BoundingBox{-eps, -eps, -eps, eps, half + eps, height + 1};
Physical Curve("ymin") = Curve In BoundingBox{-eps, -eps, -eps, half + eps, eps, height + 1};
Physical Curve("xmax") = Curve In BoundingBox{half - eps, -eps, -eps, half + eps, half + eps, height + 1};
Physical Curve("ymax") = Curve In BoundingBox{-eps, half - eps, -eps, half + eps, half + eps, height + 1};
