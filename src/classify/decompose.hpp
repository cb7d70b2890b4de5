#pragma once
// The parts of decompose() (cycles.hpp), one per step of the paper's Sect. 3.3 step 4 and
// Sect. 3.2, and the geometric helpers they share. Internal to src/classify.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "classify/cycles.hpp"
#include "mesh/union_find.hpp"

namespace funsheet::classify::parts {

/// What every part reads: the model, the curve types, the model's scale and the tolerance
/// derived from it, and the exact solid of the sections (built on first use: a convex
/// model needs none).
struct Context {
  const BRep& b;
  const CurveTypes& t;
  double scale = 1;  // the bounding-box diagonal
  double tol = 0;    // 1e-7 of it
  Context(const BRep& brep, const CurveTypes& types);
  const detail::Solid& solid() const;

 private:
  mutable std::unique_ptr<detail::Solid> solid_;
};

// --- decompose_util.cpp: geometry shared by the parts ---
/// The model's scale: its bounding-box diagonal (mesh/bbox.hpp), 1 for a model without points.
double bbox_diag(const BRep& b);
/// Three well-spread points of a point set and whether all lie on their plane (within tol).
bool fit_plane(const std::vector<Vec3>& pts, double tol, std::array<Vec3, 3>& plane, Vec3& normal);
/// The polygons without the corners that rounding to doubles made one with the previous (a
/// model vertex within rounding of the plane gives exact section points 1e-16 apart), and
/// without the polygons left with fewer than 3 corners.
std::vector<std::vector<Vec3>> without_rounded_corners(std::vector<std::vector<Vec3>> polygons, double eps);
/// A vertex's name in messages: its input point index.
std::string vname(const BRep& b, int v);
/// The curves with a segment running along the segment a-c (collinear, sharing a stretch).
std::vector<int> curves_along(const BRep& b, const Vec3& a, const Vec3& c, double tol);
/// Whether two sets of polygons have the same corners (within tol), whatever their order,
/// once the corners within tol of their neighbours' segment are dropped.
bool same_polygons(const std::vector<std::vector<Vec3>>& a, const std::vector<std::vector<Vec3>>& c, double tol);
/// The polygon as its shape: corners within tol of the previous one merged, then the corners
/// within tol of their neighbours' segment dropped (a section in rounded coordinates keeps a
/// corner wherever the plane crosses a boundary triangle's edge: 4 corners or 8 for one shape).
std::vector<Vec3> polygon_shape(const std::vector<Vec3>& q, double tol);
/// Whether a section meets the boundary cleanly: no model vertex other than `own` lies
/// inside one of the edges of its shape (polygon_shape).
bool clean_section(const BRep& b, const std::vector<std::vector<Vec3>>& polys, const std::vector<int>& own,
                   double tol);

// --- cycle_cuts.cpp: Sect. 3.3 step 4, closing the cycles of Type 2 curves and cutting them ---
/// Closes every open cycle by a virtual curve and computes each cycle's cut (d.cycles must be
/// set): appends to d.virtual_curves, d.cuts, d.problems and d.closure_curves.
void cut_cycles(const Context& x, Decomposition& d);

// --- extension_cuts.cpp: Sect. 3.2, the surfaces continued into the volume at Type 3 curves ---
/// The surfaces glued across Type 2 curves (one level 1/2 fun sheet per class).
UnionFind glued_surfaces(const Context& x);
/// Each surface at a Type 3 curve continued into the volume: appends the cuts to d.cuts (and
/// their problems) and returns, per surface, the cuts continuing it. Two coplanar surfaces
/// with one extension are glued into one set.
std::vector<std::vector<int>> extension_cuts(const Context& x, UnionFind& glued, Decomposition& d);

// --- fun_sheet_levels.cpp: Defs. 11-13, the fun sheets to insert ---
/// Level 1 (a glued set touching no Type 3 curve) and level 2 (with its extension cuts).
void level12_sheets(const Context& x, UnionFind& glued, const std::vector<std::vector<int>>& extensions,
                    Decomposition& d);
/// Level 3: two per cycle cut, one per set of extension cuts meeting along an edge.
void level3_sheets(const Context& x, UnionFind& glued, Decomposition& d);

}  // namespace funsheet::classify::parts
