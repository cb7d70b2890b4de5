#include "ops/pillow.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "mesh/reference_hex.hpp"
#include "mesh/union_find.hpp"
#include "mesh/validity.hpp"
#include "ops/entity.hpp"

namespace funsheet {

const char* to_string(PillowRefusal r) {
  switch (r) {
    case PillowRefusal::None: return "none";
    case PillowRefusal::EmptySet: return "empty_set";
    case PillowRefusal::BadFace: return "bad_face";
    case PillowRefusal::DuplicateFace: return "duplicate_face";
    case PillowRefusal::NonManifoldEdge: return "non_manifold_edge";
    case PillowRefusal::PinchedVertex: return "pinched_vertex";
    case PillowRefusal::Hole: return "hole";
    case PillowRefusal::InteriorFreeBorder: return "interior_free_border";
    case PillowRefusal::NotSeparating: return "not_separating";
    case PillowRefusal::SideIllDefined: return "side_ill_defined";
    case PillowRefusal::InvalidResult: return "invalid_result";
  }
  return "?";
}

namespace {

/// Where a walk around an edge ends: a face of F seen from `hex`, or a boundary face.
struct FanEnd {
  Index hex = kNone;
  int local = -1;
  bool boundary = false;
};

/// Walks around edge e starting in hex h, leaving h through its face at e other than local
/// face lf, crossing faces not in F (in_f[face] < 0), until a face of F or the boundary.
/// Crossed interior faces are appended (from the hex being left) to `crossed` if given.
FanEnd walk_fan(const Topology& t, Index h, int lf, Index e, const std::vector<Index>& in_f,
                std::vector<HexFace>* crossed) {
  const Index limit = static_cast<Index>(t.edge_hexes[e].size()) + 2;
  for (Index step = 0; step < limit; ++step) {
    int le = t.local_edge(h, e);
    if (le < 0) return {};
    auto ef = ref::edge_faces(le);
    int lo = ef[0] == lf ? ef[1] : ef[0];
    Index g = t.hex_faces[h][lo];
    if (in_f[g] >= 0) return {h, lo, false};
    if (t.face_valence[g] == 1) return {h, lo, true};
    if (crossed) crossed->push_back({h, lo});
    Index nb = t.neighbour(g, h);
    if (nb == kNone) return {};
    lf = t.local_face(nb, g);
    h = nb;
  }
  return {};
}

/// Corner of the reference hex across axis a from corner c.
int across(int c, int a) { return ref::kCornerNeighbours[c][a]; }

/// The analysis of a quad set shared by check_pillow_set and pillow.
struct Analysis {
  PillowResult result;
  std::vector<Index> in_f;                    // per face: position in F or -1
  std::vector<Index> f_face;                  // per quad of F: face id
  std::unordered_map<Index, int> edge_count;  // edges of F: number of quads of F
  /// Per edge of F, the walk around it on the chosen side: the crossed faces and, for a
  /// border edge, the boundary face where it ends (whose label the new side face takes).
  struct Fan {
    std::vector<HexFace> crossed;
    HexFace boundary;
  };
  std::unordered_map<Index, Fan> fan;
  std::vector<Index> f_nodes;                 // nodes of F, ascending
  std::vector<std::vector<Index>> side;       // per node of F: its side hexes S(n)
};

PillowResult refuse(PillowRefusal r, std::string msg) {
  PillowResult p;
  p.refusal = r;
  p.message = "pillow refused (" + std::string(to_string(r)) + "): " + std::move(msg);
  return p;
}

/// " at (x, y, z)": where edge e's middle is, for a refusal's message.
std::string edge_at(const HexMesh& m, const Topology& t, Index e) {
  const Vec3 p = (m.nodes[t.edges[e][0]] + m.nodes[t.edges[e][1]]) * 0.5;
  std::ostringstream o;
  o << " at (" << p.x << ", " << p.y << ", " << p.z << ")";
  return o.str();
}

/// Every quad of F is a face of the mesh, listed once.
PillowResult check_quads_listed(const HexMesh& m, const Topology& t, std::span<const HexFace> F, Analysis& A) {
  A.in_f.assign(t.num_faces(), -1);
  A.f_face.resize(F.size());
  for (size_t i = 0; i < F.size(); ++i) {
    const HexFace& q = F[i];
    if (q.hex < 0 || q.hex >= m.num_hexes() || q.local < 0 || q.local > 5)
      return refuse(PillowRefusal::BadFace, "quad " + std::to_string(i) + " (hex " + std::to_string(q.hex) +
                                                ", local face " + std::to_string(q.local) + ") does not exist");
    Index f = t.hex_faces[q.hex][q.local];
    if (A.in_f[f] >= 0)
      return refuse(PillowRefusal::DuplicateFace, "face " + std::to_string(f) + " is listed twice (quads " +
                                                      std::to_string(A.in_f[f]) + " and " + std::to_string(i) + ")");
    A.in_f[f] = static_cast<Index>(i);
    A.f_face[i] = f;
  }
  return {};
}

/// The edges of F and their number of quads: at most 2 each.
PillowResult check_manifold_edges(const HexMesh& m, const Topology& t, std::span<const HexFace> F, Analysis& A) {
  for (const HexFace& q : F)
    for (int le : ref::face_edges(q.local)) ++A.edge_count[t.hex_edges[q.hex][le]];
  for (auto [e, c] : A.edge_count)
    if (c > 2)
      return refuse(PillowRefusal::NonManifoldEdge, "edge " + std::to_string(e) + " (nodes " +
                                                        std::to_string(t.edges[e][0]) + ", " +
                                                        std::to_string(t.edges[e][1]) + ")" + edge_at(m, t, e) +
                                                        " lies in " + std::to_string(c) + " quads of the set");
  return {};
}

/// Pinched vertices: the quads of F at a node must form one fan (joined by F's edges). Also
/// lists the nodes of F.
PillowResult check_fans(const HexMesh& m, const Topology& t, std::span<const HexFace> F, Analysis& A) {
  std::vector<std::pair<Index, Index>> node_quads;  // (node, quad)
  node_quads.reserve(4 * F.size());
  for (size_t i = 0; i < F.size(); ++i)
    for (int k = 0; k < 4; ++k)
      node_quads.emplace_back(m.hexes[F[i].hex][ref::kFaces[F[i].local][k]], static_cast<Index>(i));
  std::sort(node_quads.begin(), node_quads.end());
  for (size_t b = 0; b < node_quads.size();) {
    size_t e = b;
    while (e < node_quads.size() && node_quads[e].first == node_quads[b].first) ++e;
    const Index n = node_quads[b].first;
    A.f_nodes.push_back(n);
    auto edges_at = [&](Index qi) {  // the two edges of quad qi at n
      std::array<Index, 2> out{kNone, kNone};
      int c = 0;
      for (int le : ref::face_edges(F[qi].local)) {
        Index ed = t.hex_edges[F[qi].hex][le];
        if (t.edges[ed][0] == n || t.edges[ed][1] == n) out[c++ & 1] = ed;
      }
      return out;
    };
    // The quads at n, two sharing an F edge at n joined.
    const Index k = static_cast<Index>(e - b);
    UnionFind fans_at(static_cast<size_t>(k));
    for (Index i = 0; i < k; ++i)
      for (Index j = i + 1; j < k; ++j) {
        auto ei = edges_at(node_quads[b + i].second), ej = edges_at(node_quads[b + j].second);
        for (Index x : ei)
          for (Index y : ej)
            if (x == y) fans_at.join(i, j);
      }
    size_t fans = 0;
    for (Index i = 0; i < k; ++i) fans += fans_at.find(i) == i;
    if (fans > 1)
      return refuse(PillowRefusal::PinchedVertex, "node " + std::to_string(n) + " is pinched: the set's quads there form " +
                                                      std::to_string(fans) + " fans");
    b = e;
  }
  return {};
}

/// Border loops: every border edge must lie on the mesh boundary. A loop entirely inside the
/// volume is a hole; a loop that leaves the boundary is an interior free border.
PillowResult check_border_loops(const Topology& t, const Analysis& A) {
  std::unordered_map<Index, std::vector<Index>> border_at;  // node -> border edges
  std::vector<Index> border;
  for (auto [e, c] : A.edge_count)
    if (c == 1) {
      border.push_back(e);
      border_at[t.edges[e][0]].push_back(e);
      border_at[t.edges[e][1]].push_back(e);
    }
  std::sort(border.begin(), border.end());
  std::unordered_map<Index, char> seen;
  for (Index e0 : border) {
    if (seen[e0]) continue;
    // Collect the loop (connected component of border edges) through e0.
    std::vector<Index> stack{e0}, loop;
    seen[e0] = 1;
    while (!stack.empty()) {
      Index e = stack.back();
      stack.pop_back();
      loop.push_back(e);
      for (Index n : t.edges[e])
        for (Index x : border_at[n])
          if (!seen[x]) {
            seen[x] = 1;
            stack.push_back(x);
          }
    }
    size_t inside = 0;
    Index first_inside = kNone;
    for (Index e : loop)
      if (!t.is_boundary_edge[e]) {
        ++inside;
        if (first_inside == kNone || e < first_inside) first_inside = e;
      }
    if (inside == loop.size())
      return refuse(PillowRefusal::Hole, "the set has a border loop of " + std::to_string(loop.size()) +
                                             " edges entirely inside the volume (through edge " +
                                             std::to_string(first_inside) + ")");
    if (inside > 0)
      return refuse(PillowRefusal::InteriorFreeBorder,
                    "border edge " + std::to_string(first_inside) + " (nodes " + std::to_string(t.edges[first_inside][0]) +
                        ", " + std::to_string(t.edges[first_inside][1]) + ") of the set is not on the mesh boundary");
  }
  return {};
}

/// Separation around every edge of F, on the chosen side; the fans give the labels of the new
/// side faces.
PillowResult check_separation(const HexMesh& m, const Topology& t, std::span<const HexFace> F, Analysis& A) {
  for (size_t i = 0; i < F.size(); ++i)
    for (int le : ref::face_edges(F[i].local)) {
      Index e = t.hex_edges[F[i].hex][le];
      if (A.fan.count(e)) continue;
      std::vector<HexFace> crossed;
      FanEnd end = walk_fan(t, F[i].hex, F[i].local, e, A.in_f, &crossed);
      const int c = A.edge_count[e];
      bool ok = end.hex != kNone;
      if (ok && !end.boundary) {
        const HexFace& g = F[A.in_f[t.hex_faces[end.hex][end.local]]];
        ok = c == 2 && g.hex == end.hex && g.local == end.local;
      }
      if (ok && end.boundary) ok = c == 1;
      if (!ok)
        return refuse(PillowRefusal::NotSeparating,
                      "going around edge " + std::to_string(e) + edge_at(m, t, e) + " from quad " + std::to_string(i) +
                          " on the chosen side " +
                          (end.hex == kNone ? "does not close"
                           : end.boundary   ? "reaches the mesh boundary"
                                            : "meets the set from its other side"));
      Analysis::Fan& fan = A.fan[e];
      fan.crossed = std::move(crossed);
      if (end.boundary) fan.boundary = {end.hex, end.local};
    }
  return {};
}

/// Side hexes S(n) at every node of F: a flood around the node on the chosen side, which must
/// reach every quad of F at n from its side and none from the other.
PillowResult find_side_hexes(const HexMesh& m, const Topology& t, std::span<const HexFace> F, Analysis& A) {
  A.side.resize(A.f_nodes.size());
  std::vector<std::vector<Index>> node_side_seeds(A.f_nodes.size());
  for (size_t i = 0; i < F.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      Index n = m.hexes[F[i].hex][ref::kFaces[F[i].local][k]];
      size_t pos = std::lower_bound(A.f_nodes.begin(), A.f_nodes.end(), n) - A.f_nodes.begin();
      node_side_seeds[pos].push_back(static_cast<Index>(i));
    }
  for (size_t p = 0; p < A.f_nodes.size(); ++p) {
    const Index n = A.f_nodes[p];
    auto star = t.node_hexes[n];
    std::vector<char> in(star.size(), 0);
    auto slot = [&](Index h) {
      for (size_t k = 0; k < star.size(); ++k)
        if (star[k] == h) return static_cast<Index>(k);
      return kNone;
    };
    std::vector<Index> stack{F[node_side_seeds[p][0]].hex}, S;
    in[slot(stack[0])] = 1;
    while (!stack.empty()) {
      Index h = stack.back();
      stack.pop_back();
      S.push_back(h);
      int c = static_cast<int>(std::find(m.hexes[h].begin(), m.hexes[h].end(), n) - m.hexes[h].begin());
      for (int lf = 0; lf < 6; ++lf) {
        const auto& fc = ref::kFaces[lf];
        if (std::find(fc.begin(), fc.end(), c) == fc.end()) continue;
        Index g = t.hex_faces[h][lf];
        if (A.in_f[g] >= 0 || t.face_valence[g] != 2) continue;
        Index nb = t.neighbour(g, h);
        Index s = nb == kNone ? kNone : slot(nb);
        if (s != kNone && !in[s]) {
          in[s] = 1;
          stack.push_back(nb);
        }
      }
    }
    for (Index qi : node_side_seeds[p]) {
      const HexFace& q = F[qi];
      if (!in[slot(q.hex)])
        return refuse(PillowRefusal::SideIllDefined, "at node " + std::to_string(n) + " the chosen side hexes " +
                                                         std::to_string(F[node_side_seeds[p][0]].hex) + " and " +
                                                         std::to_string(q.hex) + " are not face-connected around it");
      Index other = t.neighbour(t.hex_faces[q.hex][q.local], q.hex);
      if (other != kNone && in[slot(other)])
        return refuse(PillowRefusal::NotSeparating, "around node " + std::to_string(n) +
                                                        " the chosen side reaches hex " + std::to_string(other) +
                                                        " on the other side of quad " + std::to_string(qi));
    }
    std::sort(S.begin(), S.end());
    A.side[p] = std::move(S);
  }
  return {};
}

/// The checks of paper Sect. 3 step 4 on a quad set F (docs/operations.md), in order; each
/// fills in what the next ones read.
Analysis analyse(const HexMesh& m, const Topology& t, std::span<const HexFace> F) {
  Analysis A;
  if (F.empty()) {
    A.result = refuse(PillowRefusal::EmptySet, "the quad set is empty");
    return A;
  }
  const std::function<PillowResult()> checks[] = {
      [&] { return check_quads_listed(m, t, F, A); }, [&] { return check_manifold_edges(m, t, F, A); },
      [&] { return check_fans(m, t, F, A); },         [&] { return check_border_loops(t, A); },
      [&] { return check_separation(m, t, F, A); },      [&] { return find_side_hexes(m, t, F, A); }};
  for (const auto& check : checks)
    if (PillowResult r = check(); !r.ok()) {
      A.result = std::move(r);
      break;
    }
  return A;
}

/// Labels of the new side faces, per edge of F: the boundary face's label at a border edge,
/// else the first labelled face crossed around the edge inside the side.
std::unordered_map<Index, int> side_labels(const FaceLabels& labels, const Analysis& A) {
  std::unordered_map<Index, int> side_label;
  for (const auto& [e, fan] : A.fan) {
    int lab = kNoLabel;
    if (fan.boundary.hex != kNone) {
      lab = labels[fan.boundary.hex][fan.boundary.local];
    } else {
      for (const HexFace& c : fan.crossed)
        if (labels[c.hex][c.local] != kNoLabel) {
          lab = labels[c.hex][c.local];
          break;
        }
    }
    side_label[e] = lab;
  }
  return side_label;
}

/// The pillowed mesh, combinatorially: a twin per node of F taking its place in the side
/// hexes, and one new hex per quad of F between the quad and its twin (its side faces labelled
/// by side_labels; the quad's label moves onto the new hex).
struct Pillowed {
  HexMesh out;
  FaceLabels lab;
  std::vector<Index> twin;  // node -> its twin, kNone off F
  Index first_new = 0;      // first new hex
};
Pillowed add_pillow_hexes(const HexMesh& mesh, const FaceLabels& labels, const Topology& t,
                          std::span<const HexFace> F, const Analysis& A) {
  const std::unordered_map<Index, int> side_label = side_labels(labels, A);
  Pillowed P{mesh, labels, std::vector<Index>(mesh.num_nodes(), kNone), 0};
  for (Index n : A.f_nodes) P.twin[n] = P.out.add_node(mesh.nodes[n]);
  for (size_t p = 0; p < A.f_nodes.size(); ++p)
    for (Index h : A.side[p])
      for (Index& x : P.out.hexes[h])
        if (x == A.f_nodes[p]) x = P.twin[x];
  P.first_new = P.out.num_hexes();
  for (const HexFace& q : F) {
    const Hex& h = mesh.hexes[q.hex];  // original nodes
    const int a = ref::face_axis(q.local);
    Hex G{};
    for (int c : ref::kFaces[q.local]) {
      G[c] = h[c];
      G[across(c, a)] = P.twin[h[c]];
    }
    P.out.hexes.push_back(G);
    std::array<int, 6> gl;
    gl.fill(kNoLabel);
    gl[q.local] = labels[q.hex][q.local];
    gl[ref::opposite_face(q.local)] = kNoLabel;
    for (int le : ref::face_edges(q.local)) {
      auto ef = ref::edge_faces(le);
      int sf = ef[0] == q.local ? ef[1] : ef[0];
      auto it = side_label.find(t.hex_edges[q.hex][le]);
      gl[sf] = it == side_label.end() ? kNoLabel : it->second;
    }
    P.lab.push_back(gl);
    P.lab[q.hex][q.local] = kNoLabel;
  }
  return P;
}

/// The offset of the twin of node f_nodes[p] into its side: along the mean transversal edge on
/// the side's boundary faces, else to their mean centre, else along the mean transversal edge,
/// else to the mean centre of the side hexes.
Vec3 twin_direction(const HexMesh& mesh, const Topology& t, const Analysis& A, const std::vector<char>& f_edge,
                    size_t p) {
  const Index n = A.f_nodes[p];
  std::vector<Index> bedges, iedges;  // transversal edges: on side boundary faces / any
  std::vector<Index> bfaces;
  for (Index h : A.side[p]) {
    int c = static_cast<int>(std::find(mesh.hexes[h].begin(), mesh.hexes[h].end(), n) - mesh.hexes[h].begin());
    for (int a = 0; a < 3; ++a) {
      Index e = t.hex_edges[h][ref::local_edge(c, ref::kCornerNeighbours[c][a])];
      if (!f_edge[e]) iedges.push_back(e);
    }
    for (int lf = 0; lf < 6; ++lf) {
      const auto& fc = ref::kFaces[lf];
      Index g = t.hex_faces[h][lf];
      if (std::find(fc.begin(), fc.end(), c) == fc.end()) continue;
      if (t.face_valence[g] != 1 || A.in_f[g] >= 0) continue;
      bfaces.push_back(g);
      for (int le : ref::face_edges(lf)) {
        Index e = t.hex_edges[h][le];
        if ((t.edges[e][0] == n || t.edges[e][1] == n) && !f_edge[e]) bedges.push_back(e);
      }
    }
  }
  auto mean_dir = [&](std::vector<Index>& es) {
    std::sort(es.begin(), es.end());
    es.erase(std::unique(es.begin(), es.end()), es.end());
    Vec3 d{};
    for (Index e : es) d += mesh.nodes[t.edges[e][0] == n ? t.edges[e][1] : t.edges[e][0]] - mesh.nodes[n];
    return d / static_cast<double>(es.size());
  };
  Vec3 d{};
  if (!bfaces.empty()) {
    if (!bedges.empty()) return mean_dir(bedges);
    for (Index g : bfaces) {
      Vec3 c{};
      for (Index x : t.faces[g]) c += mesh.nodes[x];
      d += c / 4.0 - mesh.nodes[n];
    }
    return d / static_cast<double>(bfaces.size());
  }
  if (!iedges.empty()) return mean_dir(iedges);
  for (Index h : A.side[p]) {
    Vec3 c{};
    for (Index x : mesh.hexes[h]) c += mesh.nodes[x];
    d += c / 8.0 - mesh.nodes[n];
  }
  return d / static_cast<double>(A.side[p].size());
}

/// Keeps Jacobians positive where possible: halves (up to 4 times) the offsets of twins in
/// inverted hexes among the new hexes and the side hexes (the only hexes that moved).
void untangle_twins(const HexMesh& mesh, const Analysis& A, const std::vector<Vec3>& offset, Pillowed& P) {
  const Index nold = mesh.num_nodes();
  std::vector<Index> moved(P.out.hexes.size() - P.first_new);
  std::iota(moved.begin(), moved.end(), P.first_new);
  for (const auto& S : A.side) moved.insert(moved.end(), S.begin(), S.end());
  std::sort(moved.begin(), moved.end());
  moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
  auto inverted = [&](Index h) {
    for (int c = 0; c < 9; ++c)
      if (!(corner_jacobian(P.out, h, c) > 0)) return true;
    return false;
  };
  std::vector<char> orig_bad(P.out.hexes.size(), 0);
  for (Index h : moved)
    if (h < P.first_new) {
      for (int c = 0; c < 9; ++c)
        if (!(corner_jacobian(mesh, h, c) > 0)) orig_bad[h] = 1;
    }
  std::vector<double> scale(A.f_nodes.size(), 1.0);
  for (int round = 0; round < 4; ++round) {
    std::vector<char> shrink(A.f_nodes.size(), 0);
    bool any = false;
    for (Index h : moved) {
      if (orig_bad[h] || !inverted(h)) continue;
      for (Index x : P.out.hexes[h])
        if (x >= nold) {
          shrink[x - nold] = 1;
          any = true;
        }
    }
    if (!any) break;
    for (size_t p = 0; p < A.f_nodes.size(); ++p)
      if (shrink[P.twin[A.f_nodes[p]] - nold]) {
        scale[p] *= 0.5;
        P.out.nodes[P.twin[A.f_nodes[p]]] = mesh.nodes[A.f_nodes[p]] + offset[p] * scale[p];
      }
  }
}

/// The result must be a valid hex mesh (combinatorially). A twin that ends up on a
/// lower-dimensional entity than its node (e.g. F's border passes through a model vertex
/// inside a surface: the twin keeps the vertex's other surfaces) stays at the node's place:
/// the entity keeps its position.
PillowResult check_result(const HexMesh& mesh, const Topology& t, const Analysis& A, Pillowed& P) {
  Topology t2 = build_topology(P.out);
  for (const Diagnostic& d : validate(P.out, t2, 1))
    if (is_combinatorial(d.problem)) return refuse(PillowRefusal::InvalidResult, "the result would be invalid: " + d.message);
  for (Index n : A.f_nodes) {
    if (!t.is_boundary_node[n]) continue;
    std::vector<int> a = node_entity(P.out, t2, P.lab, n), b = node_entity(P.out, t2, P.lab, P.twin[n]);
    if (b.size() > a.size() && std::includes(b.begin(), b.end(), a.begin(), a.end()))
      P.out.nodes[P.twin[n]] = mesh.nodes[n];
  }
  return {};
}

}  // namespace

PillowResult check_pillow_set(const HexMesh& m, const Topology& t, std::span<const HexFace> F) {
  return analyse(m, t, F).result;
}

PillowResult pillow(HexMesh& mesh, FaceLabels& labels, std::span<const HexFace> F,
                    const PillowOptions& opt) {
  require_labels_match(mesh, labels, "pillow");
  const Topology t = build_topology(mesh);
  Analysis A = analyse(mesh, t, F);
  if (!A.result.ok()) return A.result;
  Pillowed P = add_pillow_hexes(mesh, labels, t, F, A);
  // Positions of the twins, then untangled; otherwise nothing changes.
  std::vector<char> f_edge(t.num_edges(), 0);
  for (auto [e, c] : A.edge_count) f_edge[e] = 1;
  std::vector<Vec3> offset(A.f_nodes.size());
  for (size_t p = 0; p < A.f_nodes.size(); ++p) {
    offset[p] = twin_direction(mesh, t, A, f_edge, p) * opt.fraction;
    P.out.nodes[P.twin[A.f_nodes[p]]] = mesh.nodes[A.f_nodes[p]] + offset[p];
  }
  untangle_twins(mesh, A, offset, P);
  if (PillowResult bad = check_result(mesh, t, A, P); !bad.ok()) return bad;
  PillowResult r;
  r.first_new_hex = P.first_new;
  r.first_new_node = mesh.num_nodes();
  r.twin = std::move(P.twin);
  mesh = std::move(P.out);
  labels = std::move(P.lab);
  return r;
}

std::vector<std::vector<HexFace>> crossing_free_parts(const HexMesh&, const Topology& t, std::span<const HexFace> F) {
  std::vector<Index> in_f(t.num_faces(), -1);
  for (size_t i = 0; i < F.size(); ++i) in_f[t.hex_faces[F[i].hex][F[i].local]] = static_cast<Index>(i);
  std::unordered_map<Index, std::vector<Index>> quads_at;  // edge -> quads of F
  for (size_t i = 0; i < F.size(); ++i)
    for (int le : ref::face_edges(F[i].local)) quads_at[t.hex_edges[F[i].hex][le]].push_back(static_cast<Index>(i));
  UnionFind parts(F.size());
  bool crossed = false;
  for (const auto& [e, q] : quads_at) {
    if (q.size() != 4) {  // a manifold edge, or one that no pairing resolves: one part (pillow refuses 3)
      for (Index i : q) parts.join(q[0], i);
      continue;
    }
    // The pair whose sides face into the wedge between them: the walk from one's side hex
    // around e ends at the other, seen from its side hex.
    std::vector<Index> pair;
    for (Index i : q) {
      const FanEnd end = walk_fan(t, F[i].hex, F[i].local, e, in_f, nullptr);
      if (end.hex == kNone || end.boundary) continue;
      const Index j = in_f[t.hex_faces[end.hex][end.local]];
      if (j != i && F[j].hex == end.hex && F[j].local == end.local) {
        pair = {i, j};
        break;
      }
    }
    if (pair.empty()) {  // not a crossing this resolves: all four together (the pillow refuses)
      for (Index i : q) parts.join(q[0], i);
      continue;
    }
    crossed = true;
    parts.join(pair[0], pair[1]);
    std::vector<Index> rest;
    for (Index i : q)
      if (i != pair[0] && i != pair[1]) rest.push_back(i);
    parts.join(rest[0], rest[1]);
  }
  if (!crossed) return {std::vector<HexFace>(F.begin(), F.end())};
  std::vector<std::vector<HexFace>> out;
  std::unordered_map<Index, size_t> part_of;
  for (size_t i = 0; i < F.size(); ++i) {
    auto [it, fresh] = part_of.try_emplace(parts.find(static_cast<Index>(i)), out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(F[i]);
  }
  return out;
}

std::vector<HexFace> boundary_quads(const HexMesh& m, const Topology& t) {
  std::vector<HexFace> out;
  for (Index f : t.boundary_faces) out.push_back(t.face_hexes[f][0]);
  return out;
}

std::vector<HexFace> surface_quads(const HexMesh& m, const Topology& t, const FaceLabels& L,
                                   std::span<const int> surfaces) {
  std::vector<HexFace> out;
  for (Index f : t.boundary_faces) {
    HexFace q = t.face_hexes[f][0];
    if (std::find(surfaces.begin(), surfaces.end(), L[q.hex][q.local]) != surfaces.end())
      out.push_back(q);
  }
  return out;
}

std::vector<Index> labelled_faces(const HexMesh& m, const Topology& t, const FaceLabels& L,
                                  std::span<const int> wanted) {
  std::vector<Index> out;
  for (Index f = 0; f < t.num_faces(); ++f) {
    HexFace q = t.face_hexes[f][0];
    if (std::find(wanted.begin(), wanted.end(), L[q.hex][q.local]) != wanted.end())
      out.push_back(f);
  }
  return out;
}

std::vector<HexFace> orient_faces(const HexMesh& m, const Topology& t,
                                  std::span<const Index> faces, int side,
                                  std::span<const HexFace> seeds) {
  if (side != 0 && side != 1) throw Error("orient_faces: side must be 0 or 1");
  std::vector<Index> in_f(t.num_faces(), -1);
  std::vector<Index> sorted(faces.begin(), faces.end());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (sorted[i] < 0 || sorted[i] >= t.num_faces())
      throw Error("orient_faces: face " + std::to_string(sorted[i]) + " does not exist");
    in_f[sorted[i]] = static_cast<Index>(i);
  }
  std::vector<HexFace> out(sorted.size());
  std::vector<Index> queue;
  auto assign = [&](Index i, HexFace q) {
    if (out[i].hex == kNone) {
      out[i] = q;
      queue.push_back(i);
    }  // else: first come, first served; check_pillow_set reports inconsistencies
  };
  auto propagate = [&] {
    while (!queue.empty()) {
      Index i = queue.back();
      queue.pop_back();
      HexFace q = out[i];
      for (int le : ref::face_edges(q.local)) {
        Index e = t.hex_edges[q.hex][le];
        FanEnd end = walk_fan(t, q.hex, q.local, e, in_f, nullptr);
        if (end.hex == kNone || end.boundary) continue;
        assign(in_f[t.hex_faces[end.hex][end.local]], {end.hex, end.local});
      }
    }
  };
  for (size_t i = 0; i < sorted.size(); ++i)
    if (t.face_valence[sorted[i]] == 1) assign(static_cast<Index>(i), t.face_hexes[sorted[i]][0]);
  propagate();
  for (const HexFace& q : seeds) {
    if (q.hex < 0 || q.hex >= m.num_hexes() || q.local < 0 || q.local > 5)
      throw Error("orient_faces: seed (hex " + std::to_string(q.hex) + ", face " +
                  std::to_string(q.local) + ") does not exist");
    Index i = in_f[t.hex_faces[q.hex][q.local]];
    if (i < 0)
      throw Error("orient_faces: the seed face of hex " + std::to_string(q.hex) +
                  " is not in the set");
    assign(i, q);
    propagate();
  }
  for (size_t i = 0; i < sorted.size(); ++i)
    if (out[i].hex == kNone) {
      const auto& fh = t.face_hexes[sorted[i]];
      assign(static_cast<Index>(i), fh[side].hex != kNone ? fh[side] : fh[0]);
      propagate();
    }
  return out;
}

}  // namespace funsheet
