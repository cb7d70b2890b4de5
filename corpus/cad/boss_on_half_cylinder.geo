// A half cylinder (axis x, radius 2, length 6, the half z >= 0) with a cylindrical boss of
// radius 0.8 standing on its curved top (axis z through x = 3, y = 0, up to z = 3).
// Derived by hand: the boss's base circle is concave (about 258 degrees): Type 3; every other
// curve is convex. Fun sheets: level 1 the two end caps, the bottom and the boss's top (4);
// level 2 the curved top continued under the boss as the disc the circle bounds on the
// cylinder y^2 + z^2 = 4, and the boss's wall continued down to the bottom as a tube (2);
// level 3 their other sides (2); planned: the two planes through the boss's axis (2).
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 6, 0, 0, 2};
Box(2) = {-1, -3, -3, 8, 6, 3};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {3, 0, 1, 0, 0, 2, 0.8};
BooleanUnion(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
