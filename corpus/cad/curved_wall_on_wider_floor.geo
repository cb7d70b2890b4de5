// corpus/cad/curved_wall.geo with the floor slab 1 wider on either side (x from -1 to 5):
// the arc's ends now meet the wall's own side faces, which stop at the floor (z = 1), and the
// slab goes on past them. Derived by hand: with the derived table the arc and the two lines
// where the wall's sides meet the floor are concave, Type 3. The wall's cylinder continued
// below the arc would end at its first and last rulings, x = 0 and x = 4, inside the slab
// (on no surface): its level 2 sheet would have a border inside the solid. Refused in one
// line (the extension past the curve's ends, on the cylinder continued, is not built).
SetFactory("OpenCASCADE");
Box(1) = {-1, 0, 0, 6, 3, 1};
Box(2) = {0, 0, 1, 4, 3, 2};
Cylinder(3) = {2, 5, 0, 0, 0, 4, 3.2};
BooleanIntersection(4) = {Volume{2}; Delete;}{Volume{3}; Delete;};
BooleanUnion(5) = {Volume{1}; Delete;}{Volume{4}; Delete;};
