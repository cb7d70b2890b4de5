// A 3 x 3 x 2 block with a blind hole of radius 0.6 and depth 1 drilled into its top.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 3, 2};
Cylinder(2) = {1.5, 1.5, 1, 0, 0, 2, 0.6};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
