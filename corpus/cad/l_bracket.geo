// An L bracket (two 4 x 3 x 0.8 plates at a right angle) with a hole of radius 0.5 through
// its base plate.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 0.8};
Box(2) = {0, 0, 0, 0.8, 3, 4};
BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Cylinder(3) = {2.6, 1.5, -1, 0, 0, 3, 0.5};
BooleanDifference{ Volume{1}; Delete; }{ Volume{3}; Delete; }
