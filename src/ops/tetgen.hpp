#pragma once
// A small TetGen wrapper (paper Sect. 3 step 1: "tetrahedralize"). TetGen reports errors by
// `throw int` and some bad inputs make it abort or crash, so every call runs TetGen in a
// forked child process and pipes the result back: no input can take funsheet down, and a
// failure comes back as one funsheet::Error line.
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

/// A piecewise linear complex: points and planar polygonal facets (each one polygon given by
/// point indices, in order) with a marker per facet. Facets may be internal (e.g. cut
/// polygons); TetGen then conforms to them and their triangles keep the facet's marker.
struct Plc {
  std::vector<Vec3> points;
  std::vector<std::vector<Index>> facets;
  std::vector<int> facet_markers;  // empty = all 0
};

struct TetgenOptions {
  /// Extra TetGen switches appended to the mandatory ones ("Q" for point sets, "pQ" for a
  /// PLC), e.g. "Y" (preserve the boundary), "q1.4" (quality), "a0.01" (volume bound).
  std::string switches;
  /// PLCs: when TetGen crashes (TetGen 1.5.0 asserts on some nearly degenerate inputs), try
  /// again on the PLC turned by up to three fixed rigid rotations (see tetgen.cpp).
  bool retry_rotated = true;
  /// PLCs: when TetGen lists a triangle on a facet that is not a face of its tetrahedra, or
  /// makes a flat tetrahedron (points coplanar up to rounding; see tetgen.cpp), run it again
  /// with -M (no merging of coplanar facets).
  bool retry_unmerged = true;
  /// Seconds TetGen may run (its child process is then killed; 0: no limit). TetGen 1.5.0
  /// can also loop for ever on such inputs (recoversegments -> finddirection), which then
  /// counts as a crash: a PLC is retried rotated. 30 s is far above any run of the corpus or
  /// of the external models (the longest take a few seconds; TetGen makes about 10^5 tets/s).
  double time_limit_s = 30;
};

/// The Delaunay tetrahedralization of a point set (its convex hull). No triangle tags.
TetMesh tetrahedralize_points(const std::vector<Vec3>& points, const TetgenOptions& opt = {});

/// A constrained tetrahedralization of a PLC: boundary triangles and triangles of internal
/// facets are listed in tagged_triangles with their facet's marker, each one a face of the
/// tetrahedra (checked; Error otherwise). `used_switches`, when given, receives the extra
/// switches of the run returned (opt.switches, or "M" + them after a retry).
TetMesh tetrahedralize_plc(const Plc& plc, const TetgenOptions& opt = {}, std::string* used_switches = nullptr);

}  // namespace funsheet
