// A box without its volume, and one face removed: an open shell of 5 faces, refused.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
f() = Abs(Boundary{ Volume{1}; });
Delete{ Volume{1}; }
Delete{ Surface{f(5)}; }
