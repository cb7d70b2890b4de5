// A boss off the crest of a half cylinder (radius 1.5, length 4; the boss r 0.258 at x = 0.758,
// y = -0.27), found by the property GenerateCadFamilies.RandomHalfCylindersWithABoss...: one
// ruling of the curved top at the boss's base circle came out pointing away from the circle
// (oriented from a misleading facet), so the top's extension was not taken as the disc and was
// refused ("the ruling at curve point 11 does not meet the boundary"). Rulings turned against
// both neighbours are now flipped: the corpus boss's 38 blocks.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 4, 0, 0, 1.5};
Box(2) = {-1, -2.5, -2.5, 6, 5, 2.5};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {0.75800000000000001, -0.27000000000000002, 0.75, 0, 0, 1.25, 0.25800000000000001};
BooleanUnion(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
