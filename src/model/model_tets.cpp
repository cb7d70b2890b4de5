// The boundary of a VTK legacy ASCII tetrahedral mesh as a model (e.g. the gmds/MAMBO test
// meshes: tets, plus triangles (type 5), feature segments (type 3) and corners (type 1)).
// The model's polygons are the boundary faces of the tets, oriented outward; when feature
// segments are given, the surfaces are the triangle regions they separate (one tag per
// region), otherwise build_brep groups triangles by feature angle.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>

#include "model/read_model.hpp"

namespace funsheet::detail {

void tet_boundary_model(const std::string& path, const std::vector<Vec3>& points,
                        const std::vector<std::array<Index, 4>>& tets,
                        const std::vector<std::pair<Index, Index>>& feature_edges,
                        std::vector<std::vector<Index>>& polygons, std::vector<int>& tags);

void read_vtk_tet_boundary(const std::string& path, std::vector<Vec3>& points,
                           std::vector<std::vector<Index>>& polygons, std::vector<int>& tags) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  auto fail = [&](const std::string& w) { throw Error(path + ": " + w); };
  std::string line;
  for (int i = 0; i < 3 && std::getline(in, line); ++i)
    if (i == 0 && line.rfind("# vtk DataFile", 0) != 0) fail("not a VTK legacy file");
    else if (i == 2 && line.find("ASCII") == std::string::npos) fail("only ASCII VTK is supported for models");
  std::string tok;
  std::vector<std::vector<Index>> cells;
  std::vector<int> types;
  while (in >> tok) {
    if (tok == "DATASET") {
      in >> tok;
      if (tok != "UNSTRUCTURED_GRID") fail("dataset " + tok + " is not an UNSTRUCTURED_GRID");
    } else if (tok == "POINTS") {
      long n;
      if (!(in >> n >> tok) || n < 0) fail("bad POINTS line");
      points.resize(n);
      for (long i = 0; i < n; ++i)
        if (!(in >> points[i].x >> points[i].y >> points[i].z)) fail("truncated POINTS");
    } else if (tok == "CELLS") {
      long n, size;
      if (!(in >> n >> size) || n < 0) fail("bad CELLS line");
      cells.resize(n);
      for (long c = 0; c < n; ++c) {
        long k;
        if (!(in >> k) || k < 0 || k > 1000) fail("truncated CELLS");
        cells[c].resize(k);
        for (long j = 0; j < k; ++j) {
          long v;
          if (!(in >> v)) fail("truncated CELLS");
          if (v < 0 || v >= static_cast<long>(points.size()))
            fail("cell " + std::to_string(c) + " refers to point " + std::to_string(v));
          cells[c][j] = static_cast<Index>(v);
        }
      }
    } else if (tok == "CELL_TYPES") {
      long n;
      if (!(in >> n) || n != static_cast<long>(cells.size())) fail("CELL_TYPES count differs from CELLS");
      types.resize(n);
      for (long c = 0; c < n; ++c)
        if (!(in >> types[c])) fail("truncated CELL_TYPES");
    } else if (tok == "CELL_DATA" || tok == "POINT_DATA") {
      break;  // attributes are not needed
    }
  }
  if (types.size() != cells.size()) fail("missing CELL_TYPES");
  std::vector<std::array<Index, 4>> tets;
  std::vector<std::pair<Index, Index>> feature;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& t = cells[c];
    if (types[c] == 3 && t.size() == 2) feature.push_back({t[0], t[1]});
    if (types[c] != 10) continue;
    if (t.size() != 4) fail("tetra cell " + std::to_string(c) + " has " + std::to_string(t.size()) + " points");
    tets.push_back({t[0], t[1], t[2], t[3]});
  }
  tet_boundary_model(path, points, tets, feature, polygons, tags);
}

void tet_boundary_model(const std::string& path, const std::vector<Vec3>& points,
                        const std::vector<std::array<Index, 4>>& tets,
                        const std::vector<std::pair<Index, Index>>& feature_edges,
                        std::vector<std::vector<Index>>& polygons, std::vector<int>& tags) {
  auto fail = [&](const std::string& w) { throw Error(path + ": " + w); };
  // Boundary faces: faces of exactly one tet, oriented outward.
  std::map<std::array<Index, 3>, std::pair<std::array<Index, 3>, int>> faces;  // sorted -> (oriented, count)
  std::set<std::pair<Index, Index>> feature;
  for (auto [a, b] : feature_edges) feature.insert({std::min(a, b), std::max(a, b)});
  long ntets = 0;
  for (std::size_t c = 0; c < tets.size(); ++c) {
    const auto& t = tets[c];
    ++ntets;
    const Vec3 &p0 = points[t[0]], &p1 = points[t[1]], &p2 = points[t[2]], &p3 = points[t[3]];
    double vol = dot(cross(p1 - p0, p2 - p0), p3 - p0);
    if (vol == 0) fail("tetrahedron " + std::to_string(c) + " is flat");
    std::array<std::array<Index, 3>, 4> fs{{{t[1], t[2], t[3]}, {t[0], t[3], t[2]}, {t[0], t[1], t[3]}, {t[0], t[2], t[1]}}};
    for (auto f : fs) {
      if (vol < 0) std::swap(f[1], f[2]);
      auto s = f;
      std::sort(s.begin(), s.end());
      auto [it, fresh] = faces.try_emplace(s, f, 0);
      ++it->second.second;
    }
  }
  if (ntets == 0) fail("no tetrahedra");
  std::vector<std::array<Index, 3>> tris;
  for (const auto& [s, fc] : faces) {
    if (fc.second > 2) fail("a triangle is shared by more than two tetrahedra");
    if (fc.second == 1) tris.push_back(fc.first);
  }
  // Order the boundary triangles deterministically (as read: by sorted vertex triple).
  for (const auto& t : tris) polygons.push_back({t[0], t[1], t[2]});
  if (feature.empty()) return;  // no feature edges given: build_brep segments by feature angle
  // Regions between feature segments: flood fill across non-feature edges.
  std::map<std::pair<Index, Index>, std::vector<int>> edge_tris;
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      Index a = tris[f][k], b = tris[f][(k + 1) % 3];
      edge_tris[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  tags.assign(tris.size(), -1);
  int next = 0;
  for (std::size_t seed = 0; seed < tris.size(); ++seed) {
    if (tags[seed] >= 0) continue;
    std::vector<int> stack{static_cast<int>(seed)};
    tags[seed] = next;
    while (!stack.empty()) {
      int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        Index a = tris[f][k], b = tris[f][(k + 1) % 3];
        std::pair<Index, Index> e{std::min(a, b), std::max(a, b)};
        if (feature.count(e)) continue;
        for (int g : edge_tris[e])
          if (tags[g] < 0) tags[g] = next, stack.push_back(g);
      }
    }
    ++next;
  }
}

// Medit .mesh (ASCII) tetrahedral mesh: Vertices, Tetrahedra, and optional Edges (feature
// edges, e.g. robustPolycube's). Indices are 1-based in the file, 0-based here.
void read_medit_tet_boundary(const std::string& path, std::vector<Vec3>& points,
                             std::vector<std::vector<Index>>& polygons, std::vector<int>& tags) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  auto fail = [&](const std::string& w) { throw Error(path + ": " + w); };
  std::string tok;
  std::vector<std::array<Index, 4>> tets;
  std::vector<std::pair<Index, Index>> edges;
  auto index = [&](long v, const char* what) {
    if (v < 1 || v > static_cast<long>(points.size()))
      fail(std::string(what) + " refers to vertex " + std::to_string(v) + " (1-based, " +
           std::to_string(points.size()) + " vertices)");
    return static_cast<Index>(v - 1);
  };
  bool header = false;
  while (in >> tok) {
    if (tok == "MeshVersionFormatted") {
      header = true;
      in >> tok;
    } else if (tok == "Dimension") {
      int d;
      if (!(in >> d) || d != 3) fail("only 3D Medit meshes are supported");
    } else if (tok == "Vertices") {
      long n;
      if (!(in >> n) || n < 0) fail("bad Vertices count");
      points.resize(n);
      for (long i = 0; i < n; ++i) {
        long ref;
        if (!(in >> points[i].x >> points[i].y >> points[i].z >> ref)) fail("truncated Vertices");
      }
    } else if (tok == "Edges" || tok == "Triangles" || tok == "Tetrahedra" || tok == "Quadrilaterals" ||
               tok == "Hexahedra") {
      int k = tok == "Edges" ? 2 : tok == "Triangles" ? 3 : (tok == "Tetrahedra" || tok == "Quadrilaterals") ? 4 : 8;
      long n;
      if (!(in >> n) || n < 0) fail("bad " + tok + " count");
      for (long e = 0; e < n; ++e) {
        std::array<long, 8> v{};
        for (int j = 0; j < k; ++j)
          if (!(in >> v[j])) fail("truncated " + tok);
        long ref;
        if (!(in >> ref)) fail("truncated " + tok);
        if (tok == "Edges") edges.push_back({index(v[0], "an edge"), index(v[1], "an edge")});
        if (tok == "Tetrahedra")
          tets.push_back({index(v[0], "a tetrahedron"), index(v[1], "a tetrahedron"),
                          index(v[2], "a tetrahedron"), index(v[3], "a tetrahedron")});
      }
    } else if (tok == "End") {
      break;
    } else if (!header) {
      fail("not a Medit .mesh file");
    }
  }
  if (tets.empty()) fail("no tetrahedra (a model .mesh must be a tetrahedral mesh)");
  tet_boundary_model(path, points, tets, edges, polygons, tags);
}

}  // namespace funsheet::detail
