// A box 10 x 10 x 5 with a half-cylindrical boss (radius 2.5, 2 high) standing on its top
// against its side x = -5: the circular version of gmds' B45 (a half-elliptic boss, in
// ../shared/external/models/gmds_mambo_tets). The boss's foot is a concave semicircle
// (180 degrees) between the top face and the boss's wall, whose ends meet the side face.
// The fun sheets alone leave the half disc under the boss's wall with two corners (step 5:
// three interior edges in two blocks); the plane y = 0 normal to the semicircle at its middle
// (model/brep_build.cpp, concave_half_turn) gives each half four.
// Written with Gmsh's OpenCASCADE kernel: gmsh -0 half_boss_against_wall.geo -o half_boss_against_wall.step
SetFactory("OpenCASCADE");
Box(1) = {-5, -5, -2.5, 10, 10, 5};
Cylinder(2) = {-5, 0, 2.5, 0, 0, 2, 2.5};
Box(3) = {-5, -5, 2.5, 5, 10, 2};
BooleanIntersection(4) = { Volume{2}; Delete; }{ Volume{3}; Delete; };
BooleanUnion(5) = { Volume{1}; Delete; }{ Volume{4}; Delete; };
