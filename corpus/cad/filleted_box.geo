// A 3 x 2 x 1 box with one edge (the top edge along x at y = 2) rounded with radius 0.3.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 2, 1};
f() = Fillet{1}{ 11 }{ 0.3 };
