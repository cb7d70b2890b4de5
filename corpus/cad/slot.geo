// A 6 x 3 x 2 block with a milled slot in its top: a pocket 2 x 1 with semicircular ends of
// radius 0.5, depth 1. Not yet built: the fun sheets alone leave block faces across the
// round ends, and step 5 keeps 349 secondary sheets (docs/models.md, "CAD parts").
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 6, 3, 2};
Box(2) = {2.5, 1, 1, 1, 1, 1.5};
Cylinder(3) = {2.5, 1.5, 1, 0, 0, 1.5, 0.5};
Cylinder(4) = {3.5, 1.5, 1, 0, 0, 1.5, 0.5};
BooleanUnion(5) = {Volume{2}; Delete;}{Volume{3, 4}; Delete;};
BooleanDifference(6) = {Volume{1}; Delete;}{Volume{5}; Delete;};
