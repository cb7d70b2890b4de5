// A 4 x 3 x 2 box with its four top edges rounded with radius 0.5: a loop of fillets round the
// top. Derived by hand: the bottom, the 4 sides (up to z = 1.5), the 4 fillets and the top
// (x 0.5..3.5, y 0.5..2.5 at z = 2) are 10 surfaces. The sides meet the fillets, and the
// fillets the top, tangentially, but the sides meet one another at sharp vertical edges, so
// they are not one surface (a surface with a crease inside, which no curve bounds; model/
// cad.hpp). 20 curves: the bottom's 4 edges, the 4 vertical edges, the 4 lines where a side
// meets its fillet (180 degrees), the 4 where a fillet meets the top (180 degrees), and the 4
// mitres where two fillets meet at a corner (about 125 degrees). 12 vertices: the bottom's 4
// corners, the 4 at z = 1.5 (valence 4), the top's 4 (valence 3).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
e() = Curve In BoundingBox{-0.1, -0.1, 1.9, 4.1, 3.1, 2.1};
r() = Fillet{1}{e()}{0.5};
