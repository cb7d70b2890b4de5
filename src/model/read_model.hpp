#pragma once
// Reading a polyhedral solid and building its BRep (paper Def. 7), with validation.
#include <string>
#include <vector>

#include "model/brep.hpp"

namespace funsheet {

struct ModelOptions {
  /// How polygons are grouped into surfaces.
  ///  automatic: triangle-only STL, OBJ, PLY and tet mesh boundaries by feature angle; OFF
  ///             and files with a polygon of more than three vertices by coplanarity.
  ///  polygons:  one surface per maximal set of edge-adjacent coplanar polygons.
  ///  feature_angle: adjacent facets whose normals differ by less than feature_angle_deg
  ///                 are on one surface (region growing; surfaces may be curved).
  enum class Segmentation { automatic, polygons, feature_angle };
  Segmentation segmentation = Segmentation::automatic;
  double feature_angle_deg = 30;     // triangle meshes (STL, OBJ, PLY, tet mesh boundaries)
  double coplanar_angle_deg = 0.01;  // normals closer than this: coplanar neighbours, merged
  double planarity_tol = 1e-6;       // a polygon's vertices within this * bbox diagonal of its plane
  double weld_tol = 1e-9;            // points closer than this * bbox diagonal are one point
  bool check_self_intersection = true;
  /// Block faces along each full circle (planned sheets: planes through its axis, BRep::
  /// circle_sectors): 4 (two planes) or 8 (four, 45 degrees apart).
  int circle_sectors = 4;
  /// With 4: the curves (ids of the BRep read with these options) whose circle's axis gets 8
  /// sectors all the same (generate::generate_file, --circle-sectors auto).
  std::vector<int> eight_sector_curves;
};

/// Reads OFF (own parser, indices kept), OBJ/STL/PLY (OpenMesh), and VTK legacy tet
/// meshes (their boundary triangles, grouped by surface tag when present). Throws
/// funsheet::Error "<path>: <problem>" for unreadable files and invalid solids: empty, open,
/// non-manifold, inconsistently oriented, inward oriented, several components, degenerate or
/// non-planar polygon, self-intersecting.
BRep read_model(const std::string& path, const ModelOptions& options = {});

/// Builds and validates the BRep of a polygon soup (points and polygons as in a file).
/// `triangle_mesh` selects the feature-angle segmentation under Segmentation::automatic.
/// `polygon_tags` (optional, one per polygon): polygons with different tags are never on
/// one surface (tagged tet mesh boundaries).
BRep build_brep(std::vector<Vec3> points, std::vector<std::vector<Index>> polygons,
                const std::string& source, const ModelOptions& options = {},
                bool triangle_mesh = false, const std::vector<int>& polygon_tags = {});

/// The planes of the axial cuts (classify/cycles.hpp add_axial_cuts): for every axis of
/// circles (closed curves whose points lie on a circle within 1e-3 of its radius; coaxial
/// circles share one), two perpendicular planes through it. The first plane's normal is the
/// first planar surface normal perpendicular to the axis, else the direction from the
/// circle's centre to its first point. For every axis of open arcs turning over 190 degrees
/// (within the same 1e-3), one plane through it and the first arc's middle (`arc_deg` set).
/// For every concave open curve that is planar and turns one way over 170 degrees (a boss's
/// semicircular or half-elliptic foot against a wall), the plane normal to it where it has
/// turned half (`concave_half_turn`). Their `points` are left empty.
std::vector<BRep::AxialPlane> find_axial_planes(const BRep& brep);

namespace detail {
/// CGAL checks of a closed, manifold, consistently oriented polygon mesh (model_cgal.cpp):
/// throws Error when it self-intersects (if asked) or a polygon cannot be triangulated;
/// returns the enclosed volume (positive when oriented outward).
double cgal_check_solid(const std::vector<Vec3>& points,
                        const std::vector<std::vector<Index>>& polygons,
                        const std::string& source, bool check_self_intersection);
}  // namespace detail

}  // namespace funsheet
