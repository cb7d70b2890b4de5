// A blind hole along x whose floor x = 0.63675 is a quarter of the box's 2.547 side, where
// Gmsh puts the nodes of the box's edges (4 segments each): the floor's plane passes within
// rounding of those facet corners, and its section had corners 1e-15 apart (found by the
// blind-hole property, properties/cad_hole_props.cpp).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2.5470000000000002, 2.1230000000000002, 3.2890000000000001};
Cylinder(2) = {-0.10000000000000001, 0.56515599999999999, 0.56515599999999999, 0.73675000000000002, 0, 0, 0.36515600000000004};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
