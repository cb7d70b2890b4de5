// A 10 x 8 x 4 block with a blind pocket in its top: 6 x 4 with corners rounded to radius
// 0.5, depth 2 (floor at z = 2). Derived by hand: the pocket's wall is one face (its lines and
// arcs meet tangentially), so each rim (top z = 4, floor z = 2) is one closed curve without a
// vertex, the floor's rim concave: Type 3. As for the slot (slot.geo), the floor continues as a
// ring and the wall as a tube down to the bottom, and the planes x = 5 and y = 4 (through the
// centroid of the region the rim bounds) are planned: the blind hole's 58 blocks. Each rim is
// crossed by those two planes at 4 points, one on each side, so it carries 4 block nodes, one
// per corner: step 5 puts it at the corner's middle, (2.5, 2.5) + 0.5 (-sqrt 1/2, -sqrt 1/2)
// = (2.146, 2.146) and its mirror images (ops/bends.hpp, BendPlacement), and the block
// smoothing keeps it on the corner's arc. Each block edge along a rim then runs from one
// corner to the next, turning about 45 degrees at each end.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 10, 8, 4};
Rectangle(10) = {2, 2, 2, 6, 4, 0.5};
Extrude {0, 0, 2.5} { Surface{10}; }
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
