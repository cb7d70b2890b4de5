#pragma once
// Test support for the definition suites (spec/def*_test.cpp): small mesh builders written
// for the tests (extrusion of a 2D quad mesh, padding = outward pillow of boundary faces,
// THex of a tet mesh, Kuhn tets, uniform refinement by 2) and a bundle of everything a check
// needs. Header-only so that every suite can use it.
#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "dual/sheets.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "mesh/examples.hpp"
#include "mesh/grid.hpp"
#include "mesh/labels.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"

namespace funsheet::test {

/// A mesh with its topology, dual, association and MeshOnModel (not movable: g refers to
/// the members).
struct Checked {
  HexMesh mesh;
  Topology topo;
  Sheets sheets;
  Chords chords;
  Association assoc;
  std::unique_ptr<MeshOnModel> g;
  FundamentalReport report;

  Index sheet_of(Index a, Index b) const {
    Index e = find_edge(mesh, topo, a, b);
    return e == kNone ? kNone : sheets.edge_sheet[e];
  }
  std::vector<Index> sheet_hexes(Index s) const {
    auto r = sheets.sheet_hexes[s];
    return {r.begin(), r.end()};
  }
  std::vector<Index> chord_hexes(Index k) const {
    auto r = chords.chord_hexes[k];
    return {r.begin(), r.end()};
  }
  /// The surface of the boundary face of hex h at local face lf (-1 if none).
  int surface_at(Index h, int lf) const { return assoc.face_surface[topo.hex_faces[h][lf]]; }
  /// The curve of the edge (a, b) (-1 if none).
  int curve_of(Index a, Index b) const {
    Index e = find_edge(mesh, topo, a, b);
    return e == kNone ? -1 : assoc.edge_curve[e];
  }
};

inline std::unique_ptr<Checked> finish(std::unique_ptr<Checked> c) {
  c->g = std::make_unique<MeshOnModel>(c->mesh, c->topo, c->sheets, c->chords, c->assoc);
  c->report = is_fundamental(*c->g);
  return c;
}

/// Check with the association inferred from the boundary (feature angle).
inline std::unique_ptr<Checked> check_inferred(HexMesh m, double angle = kDefaultFeatureAngle) {
  auto c = std::make_unique<Checked>();
  c->mesh = std::move(m);
  c->topo = build_topology(c->mesh);
  c->sheets = primal_sheets(c->mesh, c->topo);
  c->chords = primal_chords(c->mesh, c->topo, c->sheets);
  c->assoc = infer_association(c->mesh, c->topo, angle);
  return finish(std::move(c));
}

/// Check with the association taken from face labels.
inline std::unique_ptr<Checked> check_labelled(HexMesh m, const FaceLabels& labels) {
  auto c = std::make_unique<Checked>();
  c->mesh = std::move(m);
  c->topo = build_topology(c->mesh);
  c->sheets = primal_sheets(c->mesh, c->topo);
  c->chords = primal_chords(c->mesh, c->topo, c->sheets);
  c->assoc = association_from_labels(c->mesh, c->topo, labels);
  return finish(std::move(c));
}

/// Every boundary face of m labelled `label` (one smooth geometric surface, e.g. a sphere).
inline FaceLabels label_whole_boundary(const HexMesh& m, int label = 0) {
  Topology t = build_topology(m);
  FaceLabels l = no_labels(m);
  for (Index f : t.boundary_faces) l[t.face_hexes[f][0].hex][t.face_hexes[f][0].local] = label;
  return l;
}

/// Node and hex ids of box_grid(nx, ny, nz).
struct GridIds {
  int nx, ny, nz;
  Index node(int i, int j, int k) const { return (k * (ny + 1) + j) * (nx + 1) + i; }
  Index hex(int i, int j, int k) const { return (k * ny + j) * nx + i; }
};

/// Sweep of a 2D quad mesh (points in the xy plane, quads counter-clockwise seen from +z)
/// through `layers` layers of height 1 (the paper's Fig. 2 kind of mesh). Node (p, k) has id
/// k * points.size() + p; hex (q, k) has id k * quads.size() + q.
inline HexMesh extrude(const std::vector<std::array<double, 2>>& pts,
                       const std::vector<std::array<Index, 4>>& quads, int layers) {
  return funsheet::extrude(QuadMesh2{pts, quads}, layers, layers);  // mesh/examples.hpp
}

/// Padding: an outward pillow of the boundary faces `faces` (ids of build_topology(m)).
/// Each face f gives one new hex between f and its copy f' pushed outward by d along the
/// sum of the distinct unit normals of the padded faces at each node (so a padded box is a
/// box again). Hex ids of m are kept; new hexes follow in the order of `faces`.
inline HexMesh pad_faces(const HexMesh& m, const std::vector<Index>& faces, double d = 0.25) {
  Topology t = build_topology(m);
  HexMesh out = m;
  std::map<Index, std::vector<Vec3>> normals;
  for (Index f : faces)
    for (Index n : t.faces[f]) {
      Vec3 nf = face_normal(m, t, f);
      auto& v = normals[n];
      if (std::none_of(v.begin(), v.end(), [&](const Vec3& x) { return dot(x, nf) > 0.999; }))
        v.push_back(nf);
    }
  std::map<Index, Index> twin;
  for (auto& [n, v] : normals) {
    Vec3 s{0, 0, 0};
    for (const Vec3& x : v) s += x;
    twin[n] = out.add_node(m.nodes[n] + s * d);
  }
  for (Index f : faces) {
    auto q = t.faces[f];  // counter-clockwise seen from outside = from the new hex's inside
    out.add_hex({q[0], q[1], q[2], q[3], twin[q[0]], twin[q[1]], twin[q[2]], twin[q[3]]});
  }
  return out;
}

/// Padding of the whole boundary (the "padded grid": pillow of every boundary face).
inline HexMesh pad_boundary(const HexMesh& m, double d = 0.25) {
  Topology t = build_topology(m);
  return pad_faces(m, t.boundary_faces, d);
}

/// The boundary faces of m lying on the plane x[axis] = value (for choosing what to pad).
inline std::vector<Index> faces_on_plane(const HexMesh& m, int axis, double value) {
  Topology t = build_topology(m);
  std::vector<Index> out;
  for (Index f : t.boundary_faces) {
    bool on = true;
    for (Index n : t.faces[f]) on = on && std::abs(m.nodes[n][axis] - value) < 1e-9;
    if (on) out.push_back(f);
  }
  return out;
}

/// THex (Carey 2002): each tet split into 4 hexes, one per tet vertex, with nodes at the
/// tet's vertices, edge midpoints, face centroids and centroid (shared between tets).
/// Hex 4t + i is the hex of tet t at its vertex i.
inline HexMesh thex(const TetMesh& tm) {
  HexMesh m;
  m.nodes = tm.nodes;
  std::map<std::array<Index, 2>, Index> mid;
  std::map<std::array<Index, 3>, Index> tri;
  auto edge_node = [&](Index a, Index b) {
    std::array<Index, 2> k{std::min(a, b), std::max(a, b)};
    auto [it, fresh] = mid.try_emplace(k, m.num_nodes());
    if (fresh) m.nodes.push_back((tm.nodes[a] + tm.nodes[b]) / 2.0);
    return it->second;
  };
  auto face_node = [&](Index a, Index b, Index c) {
    std::array<Index, 3> k{a, b, c};
    std::sort(k.begin(), k.end());
    auto [it, fresh] = tri.try_emplace(k, m.num_nodes());
    if (fresh) m.nodes.push_back((tm.nodes[a] + tm.nodes[b] + tm.nodes[c]) / 3.0);
    return it->second;
  };
  for (const auto& T : tm.tets) {
    Index C = m.add_node((tm.nodes[T[0]] + tm.nodes[T[1]] + tm.nodes[T[2]] + tm.nodes[T[3]]) / 4.0);
    for (int i = 0; i < 4; ++i) {
      Index v = T[i], a = T[(i + 1) % 4], b = T[(i + 2) % 4], c = T[(i + 3) % 4];
      const Vec3& p = tm.nodes[v];
      if (dot(cross(tm.nodes[a] - p, tm.nodes[b] - p), tm.nodes[c] - p) < 0) std::swap(b, c);
      // Reference corners: 0 = v, 1/3/4 = towards a/b/c, 2/5/7 = faces vab/vac/vbc, 6 = C.
      m.hexes.push_back({v, edge_node(v, a), face_node(v, a, b), edge_node(v, b), edge_node(v, c),
                         face_node(v, a, c), C, face_node(v, b, c)});
    }
  }
  return m;
}

/// The Kuhn (Freudenthal) tet mesh of an n x n x n grid of unit cubes: each cube split into
/// 6 tets along its main diagonal, one per order of the axes. Node (i, j, k) has id
/// (k * (n + 1) + j) * (n + 1) + i.
inline TetMesh kuhn_tets(int n) {
  TetMesh t;
  auto id = [&](int i, int j, int k) { return static_cast<Index>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) t.nodes.push_back({double(i), double(j), double(k)});
  const std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<Index, 4> tet{};
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          t.tets.push_back(tet);
        }
  return t;
}

/// Uniform refinement by 2: each hex split into 8, conforming (edge midpoints, face and
/// cell centres shared by key). Sub-hex 8h + (a + 2b + 4c) is the octant (a, b, c) of hex h.
inline HexMesh refine2(const HexMesh& m) {
  HexMesh out;
  out.nodes = m.nodes;
  std::map<std::array<Index, 4>, Index> shared;  // sorted corner ids, padded with -1
  for (const Hex& h : m.hexes) {
    std::array<Index, 27> lattice{};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          std::array<int, 3> c{i, j, k};
          std::vector<Index> corners;
          for (int q = 0; q < 8; ++q) {
            bool in = true;
            for (int a = 0; a < 3; ++a)
              in = in && (c[a] == 1 || c[a] == 2 * ref::kCorner[q][a]);
            if (in) corners.push_back(h[q]);
          }
          Index id;
          if (corners.size() == 1) {
            id = corners[0];
          } else {
            Vec3 p{0, 0, 0};
            for (Index n : corners) p += m.nodes[n];
            p = p / double(corners.size());
            if (corners.size() == 8) {
              id = out.add_node(p);
            } else {
              std::sort(corners.begin(), corners.end());
              std::array<Index, 4> key{-1, -1, -1, -1};
              std::copy(corners.begin(), corners.end(), key.begin());
              auto [it, fresh] = shared.try_emplace(key, out.num_nodes());
              if (fresh) out.nodes.push_back(p);
              id = it->second;
            }
          }
          lattice[(k * 3 + j) * 3 + i] = id;
        }
    for (int c = 0; c < 2; ++c)
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) {
          Hex s{};
          for (int q = 0; q < 8; ++q)
            s[q] = lattice[((c + ref::kCorner[q][2]) * 3 + (b + ref::kCorner[q][1])) * 3 +
                           (a + ref::kCorner[q][0])];
          out.hexes.push_back(s);
        }
  }
  return out;
}

/// Violations of a report whose definition starts with `def` (e.g. "Def. 14 (1)").
inline int count_violations(const FundamentalReport& r, const std::string& def) {
  return static_cast<int>(std::count_if(r.violations.begin(), r.violations.end(),
                                        [&](const Violation& v) { return v.definition == def; }));
}

}  // namespace funsheet::test

namespace funsheet::test {
/// The node at position p (exact), or kNone.
inline Index node_at(const HexMesh& m, Vec3 p) {
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (norm(m.nodes[n] - p) < 1e-9) return n;
  return kNone;
}
/// The hex whose centroid is c (within 1e-9), or kNone.
inline Index hex_at(const HexMesh& m, Vec3 c) {
  for (Index h = 0; h < m.num_hexes(); ++h) {
    Vec3 s{0, 0, 0};
    for (Index n : m.hexes[h]) s += m.nodes[n];
    if (norm(s / 8.0 - c) < 1e-9) return h;
  }
  return kNone;
}
}  // namespace funsheet::test
