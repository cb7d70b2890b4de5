#pragma once
// A 3D geometric object in BRep form (paper Def. 7): surfaces S, curves C, vertices V, built
// from a polyhedral solid. Plain arrays; ids are positions in the vectors.
#include <array>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

struct BRep {
  /// The input polyhedron, as read (index = the vertex/face index in the input file).
  std::vector<Vec3> points;
  std::vector<std::vector<Index>> polygons;  // outward (counter-clockwise seen from outside)
  std::vector<int> polygon_surface;          // surface id of each polygon

  struct Surface {
    std::vector<Index> polygons;  // input polygons forming it
    Vec3 normal;                  // outward unit normal (planar surfaces)
    double offset = 0;            // plane: dot(normal, x) = offset
    std::vector<int> curves;      // bounding curves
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
  };
  std::vector<Surface> surfaces;
  std::vector<Curve> curves;
  std::vector<Vertex> vertices;
  int genus = 0;
  std::string source;  // file it came from (for messages)
};

}  // namespace funsheet
