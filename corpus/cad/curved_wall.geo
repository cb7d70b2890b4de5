// A floor slab 4 x 3 x 1 and, along its back, a wall up to z = 3 whose front is a vertical
// cylinder (axis x = 2, y = 5, radius 3.2): the front meets the floor along an open arc from
// (0, 2.502, 1) to (4, 2.502, 1), bulging to y = 1.8 at x = 2 (half angle asin(2/3.2) = 38.7°).
// Derived by hand: the arc is concave (270 degrees); every other curve is convex (the arc's
// end vertices meet the side faces x = 0 and x = 4 at 90 and 128.7 degrees). With the derived
// table (--solver exact --rules derived) the arc is Type 3 and both its surfaces continue:
//  - the floor's plane z = 1 under the wall, between the arc and the back y = 3:
//    area 2 sqrt(6.24) + 10.24 asin(0.625) - 8 = 3.909;
//  - the wall's cylinder below the floor, down to the bottom z = 0 along its generators:
//    an open strip of arc length 6.4 asin(0.625) = 4.321 and height 1, whose end rulings run
//    along the side faces (the open-curve ruled extension, docs/classification.md).
// Fun sheets: level 1 the bottom, front, back, the wall's top and the two side faces (6);
// level 2 the floor and the wall's front with their extensions (2); level 3 one per extension
// (2). Blocks: along x, the two side faces' layers; across (y, z) the front, the strip's level
// 3 (in front of the arc), the wall's level 2 (behind it) and the back, and the bottom, the
// floor's level 2 (below z = 1), the ring's level 3 (above it) and the wall's top: 4 x 4 cells
// less the 2 x 2 in front of the wall above the floor, 12; 2 x 12 = 24 blocks.
// With the paper's table the arc is Type 2 instead (floor and wall one level 1 sheet, the
// chain's cut two level 3 sheets): 7/0/2 fun sheets and 18 blocks (measured, not derived).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 1};
Box(2) = {0, 0, 1, 4, 3, 2};
Cylinder(3) = {2, 5, 0, 0, 0, 4, 3.2};
BooleanIntersection(4) = {Volume{2}; Delete;}{Volume{3}; Delete;};
BooleanUnion(5) = {Volume{1}; Delete;}{Volume{4}; Delete;};
