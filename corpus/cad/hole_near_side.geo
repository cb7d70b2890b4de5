// A 3.706 x 4.097 x 3.996 box with a through hole of radius 1.086 along z about
// (1.552, 2.495), 0.466 from the side x = 0 (found by the through-hole property at the
// default refinement). The arcs of the hole's blocks span up to 118 degrees; placed on the
// hole, a refined block bulges through the thin block between the hole and that side unless
// its nodes on the wall and rims stay where step 6 put them (docs/generator.md, "Step 6").
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3.706, 4.097, 3.996};
Cylinder(2) = {1.552, 2.495, -0.1, 0, 0, 4.196, 1.086};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
