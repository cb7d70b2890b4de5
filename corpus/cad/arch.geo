// An arch: a box 10 x 5 x 5 with a cylindrical tunnel through its bottom along the 5-long
// side (y). The tunnel's circle: centre 0.69 above the bottom face, radius 3.08, so its arc
// in the solid turns over 180 degrees (from -13 to 193 degrees: the bottom face cuts the
// circle at x = 5 -+ sqrt(3.08^2 - 0.69^2) = 1.998 and 8.002).
// Written with Gmsh's OpenCASCADE kernel: gmsh -0 arch.geo -o arch.step
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 10, 5, 5};
Cylinder(2) = {5, -1, 0.69, 0, 7, 0, 3.08};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
