// A 4 x 3 x 2 box with its four vertical edges rounded with radius 0.6. Derived by hand: the
// sides and the fillets meet tangentially, so they are one surface (CadOptions::
// tangent_angle_deg); with the top and the bottom, 3 surfaces, 2 closed curves (the rims, convex:
// Type 1), no vertex: the cylinder again. Its rims are planar and not circles: the two planes
// through the centroid (2, 1.5), normal to the rims' longest straight runs, x = 2 and y = 1.5
// (docs/models.md), are planned. They cross each rim at its 4 sides' middles; each run between
// two crossings holds one rounded corner, where step 5 puts its block node (ops/bends.hpp).
// Blocks: the cylinder's 2-layer O-grid (a ring of 4 and a core of 1 a layer), 10.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
e() = Curve In BoundingBox{-0.1, -0.1, -0.1, 4.1, 3.1, 2.1};
v() = {};
For i In {0:#e()-1}
  bb() = BoundingBox Curve{e(i)};
  If (Fabs(bb(0) - bb(3)) < 1e-6 && Fabs(bb(1) - bb(4)) < 1e-6)
    v() += e(i);
  EndIf
EndFor
r() = Fillet{1}{v()}{0.6};
