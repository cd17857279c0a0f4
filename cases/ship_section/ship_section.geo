// A quarter of a simplified midship section (a scaled model, x along the ship from midship,
// y across from the centreline, z up) for -scene plate_charge: the charge under the keel at
// midship, the symmetry planes x = 0 (midship) and y = 0 (centreline); the section ends on a
// transverse bulkhead at x = length (clamped).
//   bottom (flat, the wetted part) y in [0, flat], its mid-surface half its thickness above z = 0;
//   bilge: a quarter circle of radius bilge_radius from the bottom's edge to the side;
//   side: y = flat + bilge_radius, up to the deck at z = depth;
//   double bottom (height db): inner bottom, longitudinal girders on y = 0 (the centre girder,
//   on the symmetry plane: the part centre_girder_half, half its thickness), y = flat / 2 and
//   y = flat (the margin girder), transverse floors on x = frame and 2 frame.
// Joints share nodes (every surf is bounded by shared lines); quads only.
//   gmsh -2 -format msh22 ship_section.geo -o ship_section.msh
DefineConstant[ cell = {0.01, Name "cell"} ];   // cell size [m]
length = 0.3;           // midship to the bulkhead [m]
frame = 0.1;            // floor spacing [m]
flat = 0.3;             // half-breadth of the flat bottom [m]
bilge_radius = 0.1;
depth = 0.4;            // keel to deck [m]
db = 0.08;              // double-bottom height [m]
zb = 0.002;             // the bottom's mid-surface (4 mm plate)
zi = zb + db;
xs[] = {0, frame, 2 * frame, length};
ys[] = {0, flat / 2, flat};
nx = #xs[];
ny = #ys[];
Macro Count
  count = Round(span / cell) + 1;
Return

// Points: B(i, j) on the bottom, I(i, j) on the inner bottom, and per station i the bilge's
// centre C, its upper end E, the side's top S and the deck's centreline point D0.
For i In {0 : nx - 1}
  For j In {0 : ny - 1}
    pb[i * ny + j] = newp;
    Point(pb[i * ny + j]) = {xs[i], ys[j], zb};
    pi[i * ny + j] = newp;
    Point(pi[i * ny + j]) = {xs[i], ys[j], zi};
  EndFor
  pc[i] = newp;
  Point(pc[i]) = {xs[i], flat, zb + bilge_radius};
  pe[i] = newp;
  Point(pe[i]) = {xs[i], flat + bilge_radius, zb + bilge_radius};
  ps[i] = newp;
  Point(ps[i]) = {xs[i], flat + bilge_radius, depth};
  pd[i] = newp;
  Point(pd[i]) = {xs[i], 0, depth};
EndFor

// Lines along x (bottom bx, inner bottom ix, bilge edge ex, side top sx, deck centre dx).
For i In {0 : nx - 2}
  span = xs[i + 1] - xs[i];
  Call Count;
  For j In {0 : ny - 1}
    bx[i * ny + j] = newl;
    Line(bx[i * ny + j]) = {pb[i * ny + j], pb[(i + 1) * ny + j]};
    ix[i * ny + j] = newl;
    Line(ix[i * ny + j]) = {pi[i * ny + j], pi[(i + 1) * ny + j]};
    Transfinite Curve{bx[i * ny + j], ix[i * ny + j]} = count;
  EndFor
  ex[i] = newl;
  Line(ex[i]) = {pe[i], pe[i + 1]};
  sx[i] = newl;
  Line(sx[i]) = {ps[i], ps[i + 1]};
  dx[i] = newl;
  Line(dx[i]) = {pd[i], pd[i + 1]};
  Transfinite Curve{ex[i], sx[i], dx[i]} = count;
EndFor
// Lines across (bottom by, inner bottom iy), verticals of the double bottom (v), the bilge
// arcs (a), the side (s) and the deck across (dy), per station.
For i In {0 : nx - 1}
  For j In {0 : ny - 2}
    span = ys[j + 1] - ys[j];
    Call Count;
    by[i * ny + j] = newl;
    Line(by[i * ny + j]) = {pb[i * ny + j], pb[i * ny + j + 1]};
    iy[i * ny + j] = newl;
    Line(iy[i * ny + j]) = {pi[i * ny + j], pi[i * ny + j + 1]};
    Transfinite Curve{by[i * ny + j], iy[i * ny + j]} = count;
  EndFor
  span = db;
  Call Count;
  For j In {0 : ny - 1}
    v[i * ny + j] = newl;
    Line(v[i * ny + j]) = {pb[i * ny + j], pi[i * ny + j]};
    Transfinite Curve{v[i * ny + j]} = count;
  EndFor
  span = 0.5 * Pi * bilge_radius;
  Call Count;
  a[i] = newl;
  Circle(a[i]) = {pb[i * ny + ny - 1], pc[i], pe[i]};
  Transfinite Curve{a[i]} = count;
  span = depth - zb - bilge_radius;
  Call Count;
  s[i] = newl;
  Line(s[i]) = {pe[i], ps[i]};
  Transfinite Curve{s[i]} = count;
  span = flat + bilge_radius;
  Call Count;
  dy[i] = newl;
  Line(dy[i]) = {pd[i], ps[i]};
  Transfinite Curve{dy[i]} = count;
EndFor

Macro MakePanel
  loop = newll;
  Curve Loop(loop) = {edges[]};
  surf = news;
  Surface(surf) = {loop};
  Transfinite Surface{surf};
  Recombine Surface{surf};
Return

bottom[] = {};
inner[] = {};
centre[] = {};
girders[] = {};
floors[] = {};
bilge[] = {};
side[] = {};
deck[] = {};
For i In {0 : nx - 2}
  For j In {0 : ny - 2}
    edges[] = {bx[i * ny + j], by[(i + 1) * ny + j], -bx[i * ny + j + 1], -by[i * ny + j]};
    Call MakePanel;
    bottom[] += {surf};
    edges[] = {ix[i * ny + j], iy[(i + 1) * ny + j], -ix[i * ny + j + 1], -iy[i * ny + j]};
    Call MakePanel;
    inner[] += {surf};
  EndFor
  For j In {0 : ny - 1}
    edges[] = {bx[i * ny + j], v[(i + 1) * ny + j], -ix[i * ny + j], -v[i * ny + j]};
    Call MakePanel;
    If (j == 0)
      centre[] += {surf};
    Else
      girders[] += {surf};
    EndIf
  EndFor
  edges[] = {a[i], ex[i], -a[i + 1], -bx[i * ny + ny - 1]};
  Call MakePanel;
  bilge[] += {surf};
  edges[] = {ex[i], s[i + 1], -sx[i], -s[i]};
  Call MakePanel;
  side[] += {surf};
  edges[] = {dx[i], dy[i + 1], -sx[i], -dy[i]};
  Call MakePanel;
  deck[] += {surf};
EndFor
For i In {1 : nx - 2}
  For j In {0 : ny - 2}
    edges[] = {by[i * ny + j], v[i * ny + j + 1], -iy[i * ny + j], -v[i * ny + j]};
    Call MakePanel;
    floors[] += {surf};
  EndFor
EndFor

Physical Surface("bottom") = {bottom[]};
Physical Surface("inner_bottom") = {inner[]};
Physical Surface("centre_girder_half") = {centre[]};
Physical Surface("girder") = {girders[]};
Physical Surface("floor") = {floors[]};
Physical Surface("bilge") = {bilge[]};
Physical Surface("side") = {side[]};
Physical Surface("deck") = {deck[]};
// Boundary sets: the curves on x = 0 (midship) and y = 0 (centreline), the symmetry planes, and
// on x = length (the bulkhead, clamped).
eps = 1e-6;
Physical Curve("xmin") = Curve In BoundingBox{-eps, -eps, -eps, eps, 1, 1};
Physical Curve("ymin") = Curve In BoundingBox{-eps, -eps, -eps, 1, eps, 1};
Physical Curve("xmax") = Curve In BoundingBox{length - eps, -eps, -eps, length + eps, 1, 1};
