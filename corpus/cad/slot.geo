// A 6 x 3 x 2 block with a milled slot in its top: a pocket 2 x 1 with semicircular ends of
// radius 0.5, depth 1. Derived by hand: the slot's wall is one face (flat sides and round ends
// tangent), its rims closed curves without vertices, the floor's rim concave: Type 3. As for the
// blind hole, the floor continues as a ring and the wall as a tube down to the bottom, and
// the two planes through the slot's axis (x = 3 and y = 1.5, through the centroid of the
// region its rim bounds) are planned: the blind hole's 58 blocks (24 around the slot above the
// floor, 24 around the tube below it, 10 inside the tube).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 6, 3, 2};
Box(2) = {2.5, 1, 1, 1, 1, 1.5};
Cylinder(3) = {2.5, 1.5, 1, 0, 0, 1.5, 0.5};
Cylinder(4) = {3.5, 1.5, 1, 0, 0, 1.5, 0.5};
BooleanUnion(5) = {Volume{2}; Delete;}{Volume{3, 4}; Delete;};
BooleanDifference(6) = {Volume{1}; Delete;}{Volume{5}; Delete;};
