// A 6 x 3 x 2 block with a milled slot in its top: a pocket 2 x 1 with semicircular ends of
// radius 0.5, depth 1. Derived by hand: the slot's wall is one face (flat sides and round ends
// tangent), its rims closed curves without vertices, the floor's rim concave: Type 3. As for the
// blind hole, the floor continues as a ring and the wall as a tube down to the bottom. The rims
// are stadiums: the plane y = 1.5 along the slot and the planes x = 2.5 and x = 3.5 through the
// ends' centres are planned (docs/models.md). They cross each rim 6 times; each run of the rim
// between two crossings gives a block corner (step 5), so 6 block columns run round the slot:
// 4 at the corners of the box's section (3 blocks a layer: beside the wall, and two to the
// box's two sides) and 2 beside the flat sides, facing one box side (2 a layer). Above the
// floor (2 layers: the floor's level 3 sheet) 4 x 6 + 2 x 4 = 32 blocks; around the tube below
// it as many, 32; inside the tube (2 layers) a ring of 6 and a core of 2 (a hexagon as two
// quads) a layer, 16: 80 blocks. (With the two planes through the centroid: 4 columns of 3,
// a ring of 4 and a core of 1: the blind hole's 24 + 24 + 10 = 58.)
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 6, 3, 2};
Box(2) = {2.5, 1, 1, 1, 1, 1.5};
Cylinder(3) = {2.5, 1.5, 1, 0, 0, 1.5, 0.5};
Cylinder(4) = {3.5, 1.5, 1, 0, 0, 1.5, 0.5};
BooleanUnion(5) = {Volume{2}; Delete;}{Volume{3, 4}; Delete;};
BooleanDifference(6) = {Volume{1}; Delete;}{Volume{5}; Delete;};
