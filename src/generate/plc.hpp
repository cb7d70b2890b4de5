#pragma once
// The piecewise linear complex (PLC) handed to TetGen (paper Sect. 3, step 1): the model's
// boundary polygons plus the cut polygons of the fun sheets (Sect. 3.2-3.3) as internal
// facets, split where they cross each other and where they meet the model's surfaces, so
// that the tet mesh (and then the THex mesh) has an exact quad surface along every cut.
//
// The paper pillows level 2/3 sheets directly in the THex mesh of the uncut object, along
// planes; embedding the cuts in the PLC is our choice: every fun sheet then has an exact,
// labelled surface to be pillowed along (no staircase surfaces, no geometric search).
//
// All intersections are computed exactly (CGAL's exact-constructions kernel, in plc.cpp
// only); a point shared by several facets is one PLC vertex. Every facet is triangulated
// here (constrained Delaunay in its plane), so the PLC given to TetGen is a set of
// triangles, each with a marker: the model surface id, or kCutLabelBase + cut id.
#include <array>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet {
struct BRep;
}

namespace funsheet::generate {

/// A planar polygon inside the solid along which fun sheets are pillowed (a closed Type-2
/// cycle's cut, or the extension of a surface at a Type 3 curve). Its facet marker (and the
/// face label it leaves in the meshes) is kCutLabelBase + id.
/// A cut may have several polygons (one per part of its plane's section), all with its id.
struct CutPolygon {
  std::vector<Vec3> points;  // the polygon's corners, in order
  int id = 0;
  Vec3 normal{0, 0, 0};      // the cut's "+" side; zero: the corners' right-hand-rule normal
  /// The id of the cut whose faces this polygon lies on (classify::Cut::faces_of): not put
  /// into the PLC itself; -1: its own faces.
  int faces_of = -1;
};

inline int cut_label(int cut_id) { return kCutLabelBase + cut_id; }
inline bool is_cut_label(int label) { return label >= kCutLabelBase; }

struct Plc {
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> triangles;
  std::vector<int> markers;  // per triangle: model surface id, or kCutLabelBase + cut id
  /// How many PLC points are not input points of the model or the cuts (intersections).
  int intersection_points = 0;
};

/// Builds the PLC. Cut vertices within `snap_tolerance` (absolute; <= 0 picks 1e-9 of the
/// model's bounding box diagonal) of a model vertex, edge or polygon are snapped exactly
/// onto it first, so that rounding in their computation does not create slivers. Throws
/// Error (naming the model file) for a polygon with fewer than 3 distinct corners, a
/// degenerate (zero area) or self-intersecting polygon, or a PLC that validate_plc rejects.
Plc build_plc(const BRep& model, const std::vector<CutPolygon>& cuts, double snap_tolerance = 0);

/// Removes the triangles that rounding to doubles made flat: a corner m strictly between the
/// other two, a and b, on their line (an exact intersection point off it by less than an
/// ulp). Every other triangle on the edge ab is split at m, in its own orientation, so the
/// triangles stay conforming and each facet keeps its shape (m is on ab in doubles).
/// build_plc calls it before validate_plc.
void split_flat_triangles(Plc& plc);

/// Everything TetGen needs to hold before it runs (it may abort or crash otherwise), checked
/// on the final double coordinates with exact predicates: no two points closer than 1e-9 of
/// the box diagonal (TetGen would merge them); no degenerate or repeated triangle; the model
/// triangles (marker < kCutLabelBase) form a closed, consistently oriented 2-manifold; no two
/// triangles meet except in a shared vertex or a shared edge (no crossing or overlapping
/// facets). Returns the problems, one line each (empty = valid).
std::vector<std::string> validate_plc(const Plc& plc, size_t max_problems = 20);

}  // namespace funsheet::generate
