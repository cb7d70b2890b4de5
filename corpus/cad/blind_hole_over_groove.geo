// corpus/cad/blind_hole.geo (a hole of radius 0.6 about x = y = 1.5 from the top z = 2 down to
// its floor z = 1, in a block 3 x 3 x 2) over a groove in the bottom along y: x from 1.8 to 2.8,
// up to z = 0.3. Derived by hand: the wall's tube, continued down along -z, leaves through
// the bottom z = 0 where x < 1.8 and through the groove's ceiling z = 0.3 where x > 1.8 (the arc
// |theta| < 60 deg of the circle, a third of it); at x = 1.8 its rulings jump from one to the
// other along the groove's wall x = 1.8, which holds the jump (parallel to the rulings).
// Tube area 2 pi 0.6 (2/3 + 0.7/3) = 3.393 (a little less: chords). The groove's two concave
// edges are Type 3, their walls' and ceiling's planes continue too: 176 blocks (measured).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 3, 2};
Box(2) = {1.8, -1, -1, 1, 5, 1.3};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {1.5, 1.5, 1, 0, 0, 2, 0.6};
BooleanDifference(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
