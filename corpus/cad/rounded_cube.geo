// A 4 x 3 x 2 box with all 12 edges rounded with radius 0.5: 6 flat faces, 12 cylindrical
// fillets and 8 spherical corner patches, all meeting tangentially: one surface, no curve, no
// vertex (model/cad.hpp), genus 0. OpenCASCADE's corner patches have edges without a curve
// (degenerate), on which a closest-point query fails ("curve is null"); the projection onto the
// surface skips them (ModelCad.ARoundedCubeIsOneSurfaceAndProjectsOntoIt).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
e() = Curve In BoundingBox{-0.1, -0.1, -0.1, 4.1, 3.1, 2.1};
r() = Fillet{1}{e()}{0.5};
