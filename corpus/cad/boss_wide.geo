// A wide boss on a half cylinder (radius 2.039, length 7.007; the boss r 0.734 at x = 4.239,
// y = 0.077), found by the property GenerateCadFamilies.RandomHalfCylindersWithABoss...: the
// boss's wall continued down is its tube, and a ruling added between two points of its base
// circle (ruled_extension.cpp, where the exit changes facet) hit the wall's own facet at the
// next point, so it "jumped across the solid" and the part was refused. The rulings between two
// curve points skip the polygons at both: the corpus boss's 38 blocks.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 7.0069999999999997, 0, 0, 2.0390000000000001};
Box(2) = {-1, -3.0390000000000001, -3.0390000000000001, 9.0069999999999997, 6.0780000000000003, 3.0390000000000001};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {4.2388050399999999, 0.077482000000000009, 1.0195000000000001, 0, 0, 2.0125000000000002, 0.73404000000000003};
BooleanUnion(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
