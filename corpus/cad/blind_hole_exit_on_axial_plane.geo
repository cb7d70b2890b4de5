// A blind hole along y, 1.854 deep from y = 0, 0.205 from the side z = 0 (found by
// scripts/measure-holes --kind blind --seed 1, part 10). The wall's extension ends on the far
// side y = 2.808, where an axial plane x = 1.8788 meets it; that plane goes through points that
// are not doubles, so the extension's end there was off it by an ulp and crossed its cut in a
// sliver ("cut triangle ... lies outside the model"). The PLC now puts cut corners within
// rounding of an imprinted axial plane on it exactly, as it does the model's points.
SetFactory("OpenCASCADE"); Box(1) = {0, 0, 0, 3.377, 2.808, 3.644}; Cylinder(2) = {1.8788, -0.1, 1.3584, 0.0, 1.954, 0.0, 1.153}; BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
