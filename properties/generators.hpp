#pragma once
// Reusable rapidcheck generators of hex meshes and pillow surfaces (shared by the property
// suites). Kinds and sizes are drawn uniformly whatever rapidcheck's case size (uniform(),
// over rc::gen::inRange resized to the nominal size: plain inRange scales its range with the
// case size, 0 for the first case, so the first cases would always get the smallest mesh
// and the first kind); they still shrink towards the low end. Fine-grained randomness
// (jitter, growth orders) comes from a drawn seed, so a counterexample reproduces from
// RC_PARAMS.
//
//   box_grid()        nx x ny x nz grid (1..4 each), random box size, interior jitter
//   voxel_grid()      L shapes and unions of two overlapping boxes (always a manifold
//                     polycube), boundary labelled per plane, interior jitter
//   thex_mesh()       THex of TetGen's Delaunay tetrahedralization of random points
//   self_crossing()   Fig. 5 made random: a swept 2D quad mesh dual to a chord that crosses
//                     itself (its sheet is self-intersecting) and random straight chords
//   doublets()        a swept 2D grid with 1-2 doublets (a quad split along a diagonal by a
//                     node in 2 quads only, as in spec/unit/ops_refusal_test.cpp): the two
//                     sheets through each doublet touch themselves (Sheets::self_touching)
//   any_mesh()        one of the five, each with the same odds; mesh_kind(what) names it
//   pillow_surface(m) one of: the whole boundary (1/4); a random boundary patch (fixed up to
//                     a manifold, 3/8); the boundary of a random face-connected hex set (fixed
//                     up to a manifold, closed or bordered on the boundary), from a random
//                     side (3/8); Surface::kind names it
//
// Every generated mesh carries FaceLabels: boundary faces get a surface label (box sides,
// polycube planes, or THex's default 0).
#include <rapidcheck.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "coverage.hpp"
#include "mesh/examples.hpp"
#include "mesh/grid.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "ops/tetgen.hpp"
#include "ops/thex.hpp"

namespace funsheet::gen {

/// An integer uniform in [lo, hi) whatever the case size (shrinks towards lo).
template <class T>
T uniform(T lo, T hi) {
  return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange<T>(lo, hi));
}
/// A fair coin and a full-range seed, whatever the case size.
inline bool coin() { return uniform(0, 2) == 1; }
inline unsigned seed() { return *rc::gen::resize(rc::kNominalSize, rc::gen::arbitrary<unsigned>()); }

struct LabelledMesh {
  HexMesh mesh;
  FaceLabels labels;
  std::string what;  // how it was made, for failure reports
};

/// How rapidcheck prints a generated case.
inline void showValue(const LabelledMesh& m, std::ostream& os) {
  os << m.what << " (" << m.mesh.num_nodes() << " nodes, " << m.mesh.num_hexes() << " hexes)";
}

/// Boundary faces labelled by their plane: (axis, sign of the outward normal, coordinate)
/// -> one label per distinct plane (axis-aligned meshes only; before jitter).
inline FaceLabels plane_labels(const HexMesh& m) {
  Topology t = build_topology(m);
  FaceLabels L = no_labels(m);
  std::map<std::tuple<int, int, long>, int> ids;
  for (Index f : t.boundary_faces) {
    HexFace q = t.face_hexes[f][0];
    int axis = ref::face_axis(q.local), sign = q.local & 1;
    long coord = std::lround(m.nodes[t.faces[f][0]][axis] * 1000);
    auto [it, fresh] = ids.try_emplace({axis, sign, coord}, static_cast<int>(ids.size()));
    L[q.hex][q.local] = it->second;
  }
  return L;
}

/// Moves every interior node by up to `amount` (relative to `cell`) in each coordinate.
inline void jitter_interior(HexMesh& m, double amount, Vec3 cell, std::mt19937& rng) {
  Topology t = build_topology(m);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (!t.is_boundary_node[n]) m.nodes[n] += Vec3{u(rng) * cell.x, u(rng) * cell.y, u(rng) * cell.z};
}

inline rc::Gen<LabelledMesh> box_grid() {
  return rc::gen::exec([] {
    int nx = uniform(1, 5), ny = uniform(1, 5), nz = uniform(1, 5);
    Vec3 size{uniform(5, 40) / 10.0, uniform(5, 40) / 10.0, uniform(5, 40) / 10.0};
    unsigned seed = gen::seed();
    LabelledMesh r;
    r.mesh = funsheet::box_grid(nx, ny, nz, size);
    r.labels = plane_labels(r.mesh);
    std::mt19937 rng(seed);
    jitter_interior(r.mesh, 0.15, {size.x / nx, size.y / ny, size.z / nz}, rng);
    r.what = "box_grid " + std::to_string(nx) + "x" + std::to_string(ny) + "x" +
             std::to_string(nz) + " seed " + std::to_string(seed);
    return r;
  });
}

inline rc::Gen<LabelledMesh> voxel_grid() {
  return rc::gen::exec([] {
    // Two boxes [lo, hi) of cells in [0,4)^3 that overlap (so the union is a manifold).
    auto box = [] {
      std::array<int, 6> b;
      for (int a = 0; a < 3; ++a) {
        b[a] = uniform(0, 3);
        b[a + 3] = uniform(b[a] + 1, 5);
      }
      return b;
    };
    std::array<int, 6> A = box(), B = box();
    for (int a = 0; a < 3; ++a)  // force an overlap of at least one cell on every axis
      if (B[a] >= A[a + 3] || A[a] >= B[a + 3]) {
        B[a] = A[a];
        B[a + 3] = std::max(B[a + 3], A[a] + 1);
      }
    bool l_shape = coin();
    std::vector<std::array<int, 3>> cells;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) {
          auto in = [&](const std::array<int, 6>& b) {
            return i >= b[0] && i < b[3] && j >= b[1] && j < b[4] && k >= b[2] && k < b[5];
          };
          // L shape: A minus a corner box (a box minus one corner block, if it leaves cells).
          bool keep = l_shape ? in(A) && !(i >= A[3] - 1 && j >= A[4] - 1 && A[3] - A[0] > 1 &&
                                            A[4] - A[1] > 1)
                              : in(A) || in(B);
          if (keep) cells.push_back({i, j, k});
        }
    unsigned seed = gen::seed();
    LabelledMesh r;
    r.mesh = voxel_mesh(cells);
    r.labels = plane_labels(r.mesh);
    std::mt19937 rng(seed);
    jitter_interior(r.mesh, 0.15, {1, 1, 1}, rng);
    r.what = std::string(l_shape ? "voxel_grid l_shape" : "voxel_grid two_boxes") + " of " +
             std::to_string(cells.size()) + " cells seed " + std::to_string(seed);
    return r;
  });
}

/// A random tet mesh: Delaunay of a box's 8 corners and k random interior points.
inline rc::Gen<TetMesh> random_tets() {
  return rc::gen::exec([] {
    int k = uniform(0, 20);
    unsigned seed = gen::seed();
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> u(1, 999);
    std::vector<Vec3> pts;
    Vec3 size{uniform(5, 30) / 10.0, uniform(5, 30) / 10.0, uniform(5, 30) / 10.0};
    for (int c = 0; c < 8; ++c)
      pts.push_back({size.x * ref::kCorner[c][0], size.y * ref::kCorner[c][1],
                     size.z * ref::kCorner[c][2]});
    std::set<std::array<int, 3>> seen;
    while (static_cast<int>(seen.size()) < k) {
      std::array<int, 3> p{u(rng), u(rng), u(rng)};
      if (seen.insert(p).second)
        pts.push_back({size.x * p[0] / 1000, size.y * p[1] / 1000, size.z * p[2] / 1000});
    }
    return tetrahedralize_points(pts);
  });
}

inline rc::Gen<LabelledMesh> thex_mesh() {
  return rc::gen::map(random_tets(), [](const TetMesh& t) {
    ThexResult x = thex(t);
    LabelledMesh r{std::move(x.mesh), std::move(x.labels),
                   "thex of " + std::to_string(t.tets.size()) + " tets"};
    return r;
  });
}

/// A swept planar quad mesh, labelled per plane (its outline is the domain rectangle), with
/// interior jitter.
inline LabelledMesh swept(const QuadMesh2& q, int layers, double height, unsigned seed, std::string what) {
  LabelledMesh r;
  r.mesh = extrude(q, layers, height);
  r.labels = plane_labels(r.mesh);
  std::mt19937 rng(seed);
  jitter_interior(r.mesh, 0.05, {0.2, 0.2, height / layers}, rng);
  r.what = std::move(what) + " " + std::to_string(layers) + " layers seed " + std::to_string(seed);
  return r;
}

/// Fig. 5 made random: in a w x h domain, chord A enters through the top at x0, runs down to
/// y0, left to x1, up to y1 and out through the right side, crossing itself at (x0, y1) (the
/// hex there is in A's sheet twice: self-intersecting); a vertical chord L at x1 < xL < x0 and
/// a horizontal chord H at y0 < yH < y1 cross the loop (as in Fig. 5: without them the region
/// outside the loop would meet the crossing twice); more straight chords at random on the
/// other lines. Swept through 1..3 layers.
inline rc::Gen<LabelledMesh> self_crossing() {
  return rc::gen::exec([] {
    const int w = uniform(4, 8), h = uniform(4, 8);
    const int x1 = uniform(1, w - 2), xL = uniform(x1 + 1, w - 1), x0 = uniform(xL + 1, w);
    const int y0 = uniform(1, h - 2), yH = uniform(y0 + 1, h - 1), y1 = uniform(yH + 1, h);
    std::vector<ChordPath> chords{{{x0, h}, {x0, y0}, {x1, y0}, {x1, y1}, {w, y1}},
                                  {{xL, 0}, {xL, h}},
                                  {{0, yH}, {w, yH}}};
    int extra = 0;
    for (int x = 1; x < w; ++x)
      if (x != x1 && x != xL && x != x0 && coin()) chords.push_back({{x, 0}, {x, h}}), ++extra;
    for (int y = 1; y < h; ++y)
      if (y != y0 && y != yH && y != y1 && coin()) chords.push_back({{0, y}, {w, y}}), ++extra;
    return swept(dual_quad_mesh(w, h, chords), uniform(1, 4), uniform(3, 12) / 10.0, seed(),
                 "self_crossing " + std::to_string(w) + "x" + std::to_string(h) + " +" + std::to_string(extra) +
                     " chords");
  });
}

/// A 2D nx x ny grid in which 1 or 2 quads (a, b, c, d) are each replaced by the doublet
/// (a, b, c, p), (a, p, c, d) along a random diagonal a-c, p a new node between the diagonal's
/// middle and b: p is in 2 quads only, and the chords {ab, cp, da} and {bc, pa, cd} each come
/// back to a node (a, resp. c) they already end at. Swept through 1..3 layers, their sheets
/// are self-touching.
inline rc::Gen<LabelledMesh> doublets() {
  return rc::gen::exec([] {
    const int nx = uniform(1, 5), ny = uniform(1, 5);
    QuadMesh2 q;
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) q.nodes.push_back({static_cast<double>(i), static_cast<double>(j)});
    auto node = [&](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) q.quads.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
    const int count = std::min(nx * ny, uniform(1, 3));
    std::vector<int> cells(nx * ny);
    std::iota(cells.begin(), cells.end(), 0);
    for (int k = 0; k < count; ++k) {
      std::swap(cells[k], cells[uniform(k, nx * ny)]);
      std::array<Index, 4> f = q.quads[cells[k]];
      std::rotate(f.begin(), f.begin() + uniform(0, 4), f.end());  // a = f[0]: the diagonal a-c
      const auto& A = q.nodes[f[0]];
      const auto& B = q.nodes[f[1]];
      const auto& C = q.nodes[f[2]];
      const Index p = static_cast<Index>(q.nodes.size());
      q.nodes.push_back({0.375 * (A[0] + C[0]) + 0.25 * B[0], 0.375 * (A[1] + C[1]) + 0.25 * B[1]});
      q.quads[cells[k]] = {f[0], f[1], f[2], p};
      q.quads.push_back({f[0], p, f[2], f[3]});
    }
    return swept(q, uniform(1, 4), uniform(3, 12) / 10.0, seed(),
                 "doublets " + std::to_string(count) + " in " + std::to_string(nx) + "x" + std::to_string(ny));
  });
}

/// The five mesh generators, each drawn with the same odds whatever the case size
/// (rc::gen::oneOf draws its index with a size-scaled inRange: the first cases would always
/// be box grids).
inline rc::Gen<LabelledMesh> any_mesh() {
  return rc::gen::exec([] {
    switch (uniform(0, 5)) {
      case 0: return *box_grid();
      case 1: return *voxel_grid();
      case 2: return *thex_mesh();
      case 3: return *self_crossing();
      default: return *doublets();
    }
  });
}

/// The generator's name of a mesh (first word of LabelledMesh::what), for tags.
inline std::string mesh_kind(const LabelledMesh& m) { return "mesh: " + m.what.substr(0, m.what.find(' ')); }

/// Each of any_mesh()'s five generators (20 % expected) in at least `share` of the cases.
inline std::vector<test::MinShare> every_mesh(double share) {
  std::vector<test::MinShare> v;
  for (const char* k : {"box_grid", "voxel_grid", "thex", "self_crossing", "doublets"})
    v.push_back({{std::string("mesh: ") + k}, share});
  return v;
}

// ---- Pillow surfaces ----

struct Surface {
  std::vector<HexFace> F;  // quads from their side hexes
  std::string kind;        // "boundary", "patch", "hexset-in", "hexset-out"
  bool on_boundary = false;
};

inline void showValue(const Surface& s, std::ostream& os) {
  os << s.kind << " of " << s.F.size() << " quads:";
  for (size_t i = 0; i < s.F.size() && i < 64; ++i) os << " (" << s.F[i].hex << "," << s.F[i].local << ")";
  if (s.F.size() > 64) os << " ...";
}

/// Number of edge-connected components of a quad set (faces of topo).
inline int quad_components(const Topology& t, const std::vector<Index>& faces) {
  std::map<Index, std::vector<size_t>> by_edge;
  for (size_t i = 0; i < faces.size(); ++i) {
    HexFace q = t.face_hexes[faces[i]][0];
    for (int le : ref::face_edges(q.local)) by_edge[t.hex_edges[q.hex][le]].push_back(i);
  }
  std::vector<size_t> p(faces.size());
  std::iota(p.begin(), p.end(), 0);
  auto find = [&](size_t i) {
    while (p[i] != i) i = p[i] = p[p[i]];
    return i;
  };
  for (auto& [e, v] : by_edge)
    for (size_t k = 1; k < v.size(); ++k) p[find(v[k])] = find(v[0]);
  int c = 0;
  for (size_t i = 0; i < p.size(); ++i) c += find(i) == i;
  return c;
}

namespace detail {

/// Nodes of a face set where its quads form more than one fan (joined by shared edges).
inline std::vector<Index> pinched_nodes(const HexMesh& m, const Topology& t,
                                        const std::set<Index>& faces) {
  std::map<Index, std::vector<Index>> at;
  for (Index f : faces)
    for (Index n : t.faces[f]) at[n].push_back(f);
  std::vector<Index> out;
  for (auto& [n, fs] : at) {
    std::vector<size_t> p(fs.size());
    std::iota(p.begin(), p.end(), 0);
    auto find = [&](size_t i) {
      while (p[i] != i) i = p[i] = p[p[i]];
      return i;
    };
    auto share_edge_at_n = [&](Index f, Index g) {
      const auto& a = t.faces[f];
      const auto& b = t.faces[g];
      for (int i = 0; i < 4; ++i) {
        if (a[i] != n) continue;
        for (Index x : {a[(i + 1) % 4], a[(i + 3) % 4]})
          if (std::find(b.begin(), b.end(), x) != b.end()) return true;
      }
      return false;
    };
    for (size_t i = 0; i < fs.size(); ++i)
      for (size_t j = i + 1; j < fs.size(); ++j)
        if (share_edge_at_n(fs[i], fs[j])) p[find(i)] = find(j);
    int c = 0;
    for (size_t i = 0; i < fs.size(); ++i) c += find(i) == i;
    if (c > 1) out.push_back(n);
  }
  return out;
}

}  // namespace detail

/// The whole boundary.
inline Surface whole_boundary(const HexMesh& m, const Topology& t) {
  Surface s{{}, "boundary", true};
  for (Index f : t.boundary_faces) s.F.push_back(t.face_hexes[f][0]);
  return s;
}

/// A random edge-connected patch of boundary quads of `size` quads grown from a random
/// quad, then fixed up: at a pinched node all boundary quads around it are added.
inline Surface boundary_patch(const HexMesh& m, const Topology& t, int size, std::mt19937& rng) {
  const auto& B = t.boundary_faces;
  std::set<Index> F{B[std::uniform_int_distribution<size_t>(0, B.size() - 1)(rng)]};
  // Boundary quads sharing an edge.
  std::map<Index, std::vector<Index>> by_edge;
  for (Index f : B) {
    HexFace q = t.face_hexes[f][0];
    for (int le : ref::face_edges(q.local)) by_edge[t.hex_edges[q.hex][le]].push_back(f);
  }
  std::vector<Index> frontier;
  auto push_nbrs = [&](Index f) {
    HexFace q = t.face_hexes[f][0];
    for (int le : ref::face_edges(q.local))
      for (Index g : by_edge[t.hex_edges[q.hex][le]])
        if (!F.count(g)) frontier.push_back(g);
  };
  push_nbrs(*F.begin());
  while (static_cast<int>(F.size()) < size && !frontier.empty()) {
    size_t k = std::uniform_int_distribution<size_t>(0, frontier.size() - 1)(rng);
    Index g = frontier[k];
    frontier.erase(frontier.begin() + k);
    if (F.insert(g).second) push_nbrs(g);
  }
  for (;;) {
    auto pinched = detail::pinched_nodes(m, t, F);
    if (pinched.empty()) break;
    for (Index n : pinched)
      for (Index h : t.node_hexes[n])
        for (int lf = 0; lf < 6; ++lf) {
          Index f = t.hex_faces[h][lf];
          const auto& q = t.faces[f];
          if (t.face_valence[f] == 1 && std::find(q.begin(), q.end(), n) != q.end()) F.insert(f);
        }
  }
  Surface s{{}, "patch", true};
  for (Index f : F) s.F.push_back(t.face_hexes[f][0]);
  return s;
}

/// The interior faces between a random face-connected hex set K and the rest, fixed up to
/// a manifold surface bordered on the boundary: around an edge with > 2 such faces, or a
/// boundary edge with 2, or a pinched node, all hexes join K. Side: K (inside) or the rest.
/// Returns an empty surface when K swallowed every hex.
inline Surface hexset_surface(const HexMesh& m, const Topology& t, int size, bool inside,
                              std::mt19937& rng) {
  const Index nh = m.num_hexes();
  std::vector<char> K(nh, 0);
  Index seed = std::uniform_int_distribution<Index>(0, nh - 1)(rng);
  K[seed] = 1;
  std::vector<Index> frontier{seed}, members{seed};
  std::vector<Index> cand;
  auto add_nbrs = [&](Index h) {
    for (int lf = 0; lf < 6; ++lf) {
      Index nb = t.neighbour(t.hex_faces[h][lf], h);
      if (nb != kNone && !K[nb]) cand.push_back(nb);
    }
  };
  add_nbrs(seed);
  while (static_cast<int>(members.size()) < size && !cand.empty()) {
    size_t k = std::uniform_int_distribution<size_t>(0, cand.size() - 1)(rng);
    Index h = cand[k];
    cand.erase(cand.begin() + k);
    if (K[h]) continue;
    K[h] = 1;
    members.push_back(h);
    add_nbrs(h);
  }
  std::set<Index> F;
  for (int round = 0; round < 1000; ++round) {
    F.clear();
    for (Index f = 0; f < t.num_faces(); ++f)
      if (t.face_valence[f] == 2 && K[t.face_hexes[f][0].hex] != K[t.face_hexes[f][1].hex])
        F.insert(f);
    std::map<Index, int> count;
    for (Index f : F) {
      HexFace q = t.face_hexes[f][0];
      for (int le : ref::face_edges(q.local)) ++count[t.hex_edges[q.hex][le]];
    }
    bool changed = false;
    for (auto [e, c] : count)
      if (c > 2 || (c == 2 && t.is_boundary_edge[e]))
        for (Index h : t.edge_hexes[e])
          if (!K[h]) K[h] = changed = true;
    if (!changed)
      for (Index n : detail::pinched_nodes(m, t, F))
        for (Index h : t.node_hexes[n])
          if (!K[h]) K[h] = changed = true;
    if (!changed) break;
  }
  Surface s{{}, inside ? "hexset-in" : "hexset-out", false};
  for (Index f : F) {
    const auto& fh = t.face_hexes[f];
    s.F.push_back(K[fh[0].hex] == inside ? fh[0] : fh[1]);
  }
  return s;
}

/// Whether an edge of F's quads is an interior edge of m in fewer than 3 hexes (a doublet's
/// edge, as in doublets()). Pillowing F puts new hexes around it; extracting them again would
/// restore the low-valence edge, which extraction refuses (ExtractRefusal::LowValenceEdge).
inline bool low_valence_edge_on(const Topology& t, const std::vector<HexFace>& F) {
  for (const HexFace& q : F)
    for (int le : ref::face_edges(q.local)) {
      const Index e = t.hex_edges[q.hex][le];
      if (!t.is_boundary_edge[e] && t.edge_hexes[e].size() < 3) return true;
    }
  return false;
}

/// One of the three kinds, for a given mesh: the whole boundary 1/4, a boundary patch 3/8,
/// the boundary of a hex set 3/8 (inside or outside, half each), whatever the case size.
/// A hex set whose fix-up swallows every hex is retried smaller from other seeds; when none
/// is left (e.g. one hex) the case becomes a patch (Surface::kind says what it is).
/// (The mesh is copied: rapidcheck re-runs generators to print a counterexample.)
inline rc::Gen<Surface> pillow_surface(const HexMesh& m) {
  return rc::gen::exec([m] {
    Topology t = build_topology(m);
    const int kind = uniform(0, 8);
    std::mt19937 rng(seed());
    const int nb = static_cast<int>(t.boundary_faces.size());
    if (kind < 2) return whole_boundary(m, t);
    if (kind < 5) return boundary_patch(m, t, uniform(1, nb + 1), rng);
    int size = uniform(1, std::max(2, m.num_hexes() / 2 + 1));
    const bool inside = coin();
    for (int attempt = 0; attempt < 8; ++attempt, size = std::max(1, size / 2)) {
      Surface s = hexset_surface(m, t, size, inside, rng);
      if (!s.F.empty()) return s;
    }
    return boundary_patch(m, t, std::uniform_int_distribution<int>(1, nb)(rng), rng);
  });
}

}  // namespace funsheet::gen
