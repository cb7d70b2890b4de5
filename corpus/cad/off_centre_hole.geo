// A 2.327 x 2.211 x 2.742 box with a through hole of radius 0.661 along y, 0.27 from the side
// x = 0 (a random part a rapidcheck run found refused before the axial planes were imprinted
// on the faces: its cut crossed the hole wall's triangles in a zigzag, and two points of the
// PLC coincided; docs/models.md, "CAD parts").
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2.3273375779756624, 2.211056454322652, 2.7421422943629326};
Cylinder(2) = {0.9286859062658948, -0.1, 1.263492543412176, 0, 2.4110564543226523, 0, 0.6613599465287954};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
