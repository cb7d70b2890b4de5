#pragma once
// The core data structure: plain arrays, VTK node order (paper Def. 1: H, and N; F and E are
// derived by Topology). Nothing else lives here.
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace funsheet {

using Index = std::int32_t;          // node, edge, face, hex, sheet and chord ids
inline constexpr Index kNone = -1;   // "no such entity"

struct Vec3 {
  double x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(double a, double b, double c) : x(a), y(b), z(c) {}
  constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(double s) const { return {x / s, y / s, z / s}; }
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  constexpr bool operator==(const Vec3&) const = default;
};
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a) { double n = norm(a); return n > 0 ? a / n : a; }

using Hex = std::array<Index, 8>;

/// A hexahedral mesh: node positions and 8-node cells in VTK order
/// (0-1-2-3 bottom, 4-5-6-7 top, node i joined to i+4). Gmsh and Medit use the same order.
struct HexMesh {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;

  Index num_nodes() const { return static_cast<Index>(nodes.size()); }
  Index num_hexes() const { return static_cast<Index>(hexes.size()); }
  Index add_node(const Vec3& p) { nodes.push_back(p); return num_nodes() - 1; }
  Index add_hex(const Hex& h) { hexes.push_back(h); return num_hexes() - 1; }
};

/// A tetrahedral mesh (input of THex, paper Sect. 3 step 1). Tets are positively oriented
/// when (p1-p0, p2-p0, p3-p0) is right-handed.
struct TetMesh {
  std::vector<Vec3> nodes;
  std::vector<std::array<Index, 4>> tets;
  /// Optional per boundary triangle labels (e.g. model surface or TetGen facet marker):
  /// triangles listed here with their label; unlisted boundary triangles have no label.
  std::vector<std::array<Index, 3>> tagged_triangles;
  std::vector<int> triangle_tags;
};

/// Every user-facing failure (bad file, impossible option, refused operation) is an Error
/// whose message is one line naming the file or entity and what is wrong.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace funsheet
