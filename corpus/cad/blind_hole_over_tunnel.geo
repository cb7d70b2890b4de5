// corpus/cad/blind_hole.geo (a hole of radius 0.6 about x = y = 1.5 from the top z = 2 down to
// its floor z = 1, in a block 3 x 3 x 2) over a tunnel through the block along y: x from 1.8
// to 2.8, z from 0.3 to 0.6. Derived by hand: the wall's tube, continued down along -z, leaves
// through the bottom z = 0 where x < 1.8; where x > 1.8 (the arc |theta| < 60 deg of the
// circle, a third of it) it leaves through the tunnel's ceiling z = 0.6, enters the solid
// again through its floor z = 0.3 and leaves through the bottom. At x = 1.8 the rulings pass
// the tunnel's wall x = 1.8, which holds the part between ceiling and floor (parallel to the
// rulings); the pieces below the floor join the first ones there. Tube area
// 2 pi 0.6 (1 - 0.3 / 3) = 3.393 (a little less: chords).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 3, 2};
Box(2) = {1.8, -1, 0.3, 1, 5, 0.3};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {1.5, 1.5, 1, 0, 0, 2, 0.6};
BooleanDifference(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
