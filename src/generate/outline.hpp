#pragma once
// The facets of the PLC that stand for the model's surfaces (paper Sect. 3, step 1: a coarse
// tet mesh of the object). A triangulated model (STL, the tagged tet meshes) describes
// each planar surface by many triangles; handing them to TetGen one by one makes a tet mesh
// as fine as the triangulation, and every extra tet is 4 more hexes to extract in step 5.
// So each planar surface bounded by one loop becomes one polygon: its outline, without
// the points inside it, and without the points along a straight curve that are not model
// vertices (dropped on both sides of the curve, so neighbouring facets still share edges).
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {
struct BRep;
}

namespace funsheet::generate {

struct SurfaceFacet {
  std::vector<Index> loop;  // input point indices, counter-clockwise seen from outside
  int surface = 0;
};

/// One facet per planar surface bounded by a single loop (its outline, simplified as
/// above); the surface's own polygons otherwise (a non-planar surface, or one with holes).
/// `tolerance` (absolute) bounds how far a dropped curve point may lie from the straight
/// segment that replaces it; <= 0 picks 1e-9 of the bounding box diagonal.
std::vector<SurfaceFacet> surface_facets(const BRep& model, double tolerance = 0);

}  // namespace funsheet::generate
