#pragma once
// A 3D geometric object in BRep form (paper Def. 7): surfaces S, curves C, vertices V, built
// from a polyhedral solid. Plain arrays; ids are positions in the vectors.
//
// Conventions (see docs/models.md):
// - points/polygons are the input file's, index for index (OFF: vertex i of the file is
//   points[i]; exactly coincident points are welded onto the first one).
// - polygons are oriented counter-clockwise seen from outside (checked on reading).
// - a surface is a maximal edge-connected set of polygons whose normals agree within the
//   coplanarity tolerance (polygon input) or the feature angle (triangle meshes).
// - a curve is a maximal chain of polygon edges between the same two surfaces, split at
//   vertices. surfaces[0] is on the LEFT walking points.front() -> points.back() seen from
//   outside (its polygons contain the directed edges points[k] -> points[k+1]); surfaces[1]
//   is on the right. For an open curve vertices[0] is at points.front(), and
//   point(vertices[0]) <= point(vertices[1]). A closed curve (no vertex on it) has
//   vertices = {-1, -1} and points.front() == points.back().
// - a vertex is a point where >= 3 surfaces meet (>= 3 curve ends). Its curves are listed
//   counter-clockwise around the outward normal (right-hand rule), starting at its smallest
//   curve id; a curve with both ends at one vertex appears twice. For a 4-valent vertex,
//   curves[k] and curves[(k + 2) % 4] are opposite.
// - vertices are sorted by input point index; curves by their ends (traced from the
//   vertices in that order); surfaces by their smallest polygon index.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

class CadGeometry;

struct BRep {
  /// The input polyhedron, as read (index = the vertex/face index in the input file).
  std::vector<Vec3> points;
  std::vector<std::vector<Index>> polygons;  // outward (counter-clockwise seen from outside)
  std::vector<int> polygon_surface;          // surface id of each polygon

  struct Surface {
    std::vector<Index> polygons;  // input polygons forming it
    Vec3 normal;                  // outward unit normal (planar surfaces; else area-weighted mean)
    double offset = 0;            // plane: dot(normal, x) = offset
    std::vector<int> curves;      // bounding curves
    bool planar = true;           // all its polygons on one plane (within the tolerance)
  };
  struct Curve {
    std::array<int, 2> surfaces{-1, -1};  // left/right surfaces
    std::array<int, 2> vertices{-1, -1};  // end vertices (-1, -1 for a closed curve)
    std::vector<Index> points;            // polyline of input point indices, end to end
    double dihedral_deg = 180;            // interior dihedral angle (< 180 convex)
    bool convex = true;
  };
  struct Vertex {
    Index point = kNone;      // input point index
    std::vector<int> curves;  // incident curves, in cyclic order around the outward normal
    int valence() const { return static_cast<int>(curves.size()); }
  };
  /// A plane through the axis of circles, along which an axial cut is planned (classify's
  /// add_axial_cuts; find_axial_planes in read_model.hpp).
  struct AxialPlane {
    std::array<Vec3, 3> through;  // exactly through these: the circle's centre, a point on the
                                  // axis, a point of the circle in the plane
    Vec3 normal;                  // unit normal
    std::vector<int> curves;      // the circles (or wide arcs) whose axis it holds
    std::vector<Index> points;    // the input points on it (exact_planar puts them on it exactly)
    double arc_deg = 0;           // through the middle of arcs turning this much (0: circles)
    bool concave_half_turn = false;  // normal to a concave arc at its middle (not through an axis)
  };
  std::vector<Surface> surfaces;
  std::vector<Curve> curves;
  std::vector<Vertex> vertices;
  std::vector<int> point_vertex;  // vertex id of each input point, -1 if none
  int genus = 0;
  std::string source;  // file it came from (for messages)
  /// Read from a CAD file (model/cad.hpp): its exact surfaces and curves; else null.
  std::shared_ptr<const CadGeometry> cad;
  /// A CAD part meshed with its axial planes imprinted (cad.hpp): those planes, the polygons
  /// having edges along every line where one meets the boundary. Empty otherwise.
  std::vector<AxialPlane> axial_planes;
  /// How many block faces run along each full circle: the planes through its axis
  /// (find_axial_planes) are half as many, 180 / (circle_sectors / 2) degrees apart; 4 or 8
  /// (ModelOptions::circle_sectors).
  int circle_sectors = 4;
  /// Curves whose circle's axis gets 8 sectors when circle_sectors is 4 (ModelOptions::
  /// eight_sector_curves).
  std::vector<int> eight_sector_curves;
  /// Why a CAD part with circles could not be meshed with its axial planes imprinted (its
  /// facets are then Gmsh's of the faces as read); empty otherwise.
  std::string imprint_problem;

  /// The vertex at input point p, or -1.
  int vertex_at(Index p) const {
    return p >= 0 && p < static_cast<Index>(point_vertex.size()) ? point_vertex[p] : -1;
  }
  /// The curve joining input points p and q (ends), or -1 (first such curve).
  int curve_between(Index p, Index q) const {
    for (std::size_t c = 0; c < curves.size(); ++c) {
      const Curve& k = curves[c];
      if (k.points.empty() || k.vertices[0] < 0) continue;
      Index a = k.points.front(), b = k.points.back();
      if ((a == p && b == q) || (a == q && b == p)) return static_cast<int>(c);
    }
    return -1;
  }
};

}  // namespace funsheet
