// corpus/cad/blind_hole.geo (a hole of radius 0.6 about x = y = 1.5 from the top z = 2 down to
// its floor z = 1, in a block 3 x 3) over a curved bottom: the cylinder about the line y = 1.5,
// z = 4 of radius 4 (z = 0 under the axis, 4 - sqrt(16 - 1.5^2) = 0.292 at the sides y = 0, 3).
// Derived by hand: the bottom is one surface, so the curves, types and fun sheets are the
// blind hole's (6/2/2 + 2) and so are its 58 blocks. The wall's tube, continued down along its
// generators (-z), leaves through the curved bottom, a different facet of it between most
// pairs of rulings: the ruled extension adds a ruling wherever its exit changes facet, so that
// each strip leaves through one plane (docs/classification.md). Tube height 1 - z(y), z(y) about
// (y - 1.5)^2 / 8, mean 0.36 / 16 over the circle: area 2 pi 0.6 (1 - 0.0225) = 3.686.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 3, 2};
Cylinder(2) = {-1, 1.5, 4, 5, 0, 0, 4};
BooleanIntersection(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {1.5, 1.5, 1, 0, 0, 2, 0.6};
BooleanDifference(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
