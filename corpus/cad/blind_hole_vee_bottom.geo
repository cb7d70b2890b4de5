// corpus/cad/blind_hole.geo (a hole of radius 0.6 about x = y = 1.5 from the top z = 2 down to
// its floor z = 1) in a block 3 x 3 whose bottom is two planes meeting along the line x = 1.3,
// z = 0 (z = 0.3 at the sides x = 0 and x = 3), off the hole's axis. Derived by hand: the wall's
// tube, continued down along -z, leaves through both bottom planes, z = 0.3 (1.3 - x) / 1.3
// and z = 0.3 (x - 1.3) / 1.7, changing at the two points of the circle where x = 1.3 (cos
// theta = -1/3), where the ruled extension adds a ruling ending on the ridge. 65 blocks
// (measured). With the ridge under the axis (x = 1.5, on the plane planned through it) the PLC
// is refused: TetGen's input would have two triangles crossing, by rounding.
SetFactory("OpenCASCADE");
Point(1) = {0, 0, 0.3}; Point(2) = {1.3, 0, 0}; Point(3) = {3, 0, 0.3}; Point(4) = {3, 0, 2}; Point(5) = {0, 0, 2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 1};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Extrude {0, 3, 0} { Surface{1}; }
Cylinder(10) = {1.5, 1.5, 1, 0, 0, 2, 0.6};
BooleanDifference(11) = {Volume{1}; Delete;}{Volume{10}; Delete;};
