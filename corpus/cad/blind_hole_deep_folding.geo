// A blind hole of radius 0.881 along z at (3.632, 1.304), from the bottom z = 0 up to its floor
// z = 1.922, in a box 4.92 x 3.502 x 4.902 (scripts/measure-holes --kind blind, seed 1, part 5).
// Step 6's placement folds 54 of its refined hexes with the edges' full turning share, with
// the folded blocks' edges graded and straightened, and with every edge graded. Smoothed, the
// better of the first two ended at min scaled Jacobian 0.21, the last at 0.86: every placement tried is
// smoothed and the best kept (docs/generator.md, "Step 6").
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4.92, 3.502, 4.902};
Cylinder(2) = {3.6324, 1.3043, -0.1, 0.0, 0.0, 2.022, 0.8809};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
