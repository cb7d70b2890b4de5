// A block 20 x 24 x 16 about the origin with two bores of radius 5 crossing at its centre,
// along x and along y. Derived by hand: 10 surfaces (6 faces, 4 half walls of the bores), 20
// curves (12 edges, 4 rim circles, and the 4 half ellipses where the walls meet, in the planes
// x = y and x = -y, convex 124.5 degrees), 10 vertices (8 corners and (0, 0, +-5), where the
// 4 half ellipses meet: 4-valent). The axial planes of the x bore are y = 0 and z = 0, of the y
// bore x = 0 and z = 0: three planes, z = 0 holding all four rims. The classification makes one
// ellipse (the plane x = y or x = -y) a cycle of Type 2 curves; the disc it bounds is the void
// where the bores meet: the cycle goes round a void, no surface inside the solid spans it, and
// the cut is refused (the section of its plane beside it, out to the block's faces, is a cut,
// but its level 3 sheets are not level 3 at the two 4-valent vertices: not built).
SetFactory("OpenCASCADE");
Box(1) = {-10, -12, -8, 20, 24, 16};
Cylinder(2) = {-11, 0, 0, 22, 0, 0, 5};
Cylinder(3) = {0, -13, 0, 0, 26, 0, 5};
BooleanUnion(4) = {Volume{2}; Delete;}{Volume{3}; Delete;};
BooleanDifference(5) = {Volume{1}; Delete;}{Volume{4}; Delete;};
