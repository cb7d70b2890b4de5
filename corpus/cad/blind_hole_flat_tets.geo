// A blind hole along x drilled from the far side x = 4.878 down to x = 1.473 (found by the
// blind-hole property, properties/cad_hole_props.cpp). Without a quality bound TetGen 1.5
// returned a tet flat to rounding on the axial plane y = 0.7535, where the floor's ring
// meets the top: its THex hexes lay on no side of the plane ("both hexes at a quad of cut 2
// lie on one side of it"). Step 2 now finds flat tets and runs TetGen again with -q2.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4.8780000000000001, 2.1440000000000001, 3.0830000000000002};
Cylinder(2) = {4.9779999999999998, 0.75350137600000011, 1.3294140160000003, -3.5048439999999998, 0, 0, 0.53814400000000007};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
