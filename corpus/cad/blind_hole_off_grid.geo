// The box and hole of blind_hole_shallow.geo, 0.665 deep: its axis y = z = 0.565156 is not a
// double, so the points Gmsh puts on the axial planes are off them by ulps (the PLC puts
// them on the planes exactly). The wall's extension ran from the curve points as read, an ulp
// off the axial plane y = 0.565156, and crossed its facet in a sliver ("cut triangle ... lies
// outside the model"); it now starts from the points where the PLC has them. Found by the
// blind-hole property, properties/cad_hole_props.cpp.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2.5470000000000002, 2.1230000000000002, 3.2890000000000001};
Cylinder(2) = {-0.10000000000000001, 0.56515599999999999, 0.56515599999999999, 0.76476700000000009, 0, 0, 0.36515600000000004};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
