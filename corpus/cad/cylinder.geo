// A cylinder of radius 1 and height 2 (issue 12: the 2-layer O-grid, 10 blocks).
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 2, 1};
