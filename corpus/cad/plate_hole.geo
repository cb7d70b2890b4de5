// A 4 x 3 x 1 plate with a through hole of radius 0.7 at its centre (issue 12: 24 blocks).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 1};
Cylinder(2) = {2, 1.5, -1, 0, 0, 3, 0.7};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
