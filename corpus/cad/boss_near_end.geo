// A half cylinder (axis x, radius 2.493, length 5.703) with a cylindrical boss (radius 0.521,
// axis z, standing 1.94 high from z = 1.25) on its curved top, 0.54 from the end x = 0: the
// case GenerateCadFamilies.RandomHalfCylindersWithABoss... found (seed 7186715419019749056).
// Its 38 blocks are fundamental at step 5; the block smoothing then slid two nodes of the
// curved top to 0.003 from the end's semicircle, so one block face on the top had all four
// corners within the association's tolerance of the end face, was associated with it
// (Def. 8), and the blocks were no longer fundamental on the STEP file. The smoothing now
// keeps surface nodes off their surface's curves (docs/generator.md, "Step 6").
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 5.7030000000000003, 0, 0, 2.4929999999999999};
Box(2) = {-1, -3.4929999999999999, -3.4929999999999999, 7.7030000000000003, 6.9859999999999998, 3.4929999999999999};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {1.0613071860000001, 0.34652700000000003, 1.2464999999999999, 0, 0, 1.9435, 0.52103699999999997};
BooleanUnion(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
