#include "mesh/validity.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "mesh/huge_pages.hpp"
#include "mesh/reference_hex.hpp"

namespace funsheet {

const char* to_string(Problem p) {
  switch (p) {
    case Problem::RepeatedNode: return "repeated_node";
    case Problem::DuplicateHex: return "duplicate_hex";
    case Problem::FaceInThreeHexes: return "face_in_three_hexes";
    case Problem::InconsistentOrientation: return "inconsistent_orientation";
    case Problem::NonManifoldBoundaryEdge: return "non_manifold_boundary_edge";
    case Problem::PinchedBoundaryVertex: return "pinched_boundary_vertex";
    case Problem::NonPositiveJacobian: return "non_positive_jacobian";
  }
  return "?";
}

bool is_combinatorial(Problem p) { return p != Problem::NonPositiveJacobian; }

namespace {

struct Frame {
  Vec3 a, b, c;
};

Frame corner_frame(const HexMesh& m, Index h, int c) {
  const Hex& x = m.hexes[h];
  if (c < 8) {
    const Vec3& p = m.nodes[x[c]];
    const auto& f = ref::kJacobianFrame[c];
    return {m.nodes[x[f[0]]] - p, m.nodes[x[f[1]]] - p, m.nodes[x[f[2]]] - p};
  }
  // Centre: the three principal axes (Verdict's node 8).
  auto P = [&](int i) { return m.nodes[x[i]]; };
  Vec3 ax = (P(1) - P(0)) + (P(2) - P(3)) + (P(5) - P(4)) + (P(6) - P(7));
  Vec3 ay = (P(3) - P(0)) + (P(2) - P(1)) + (P(7) - P(4)) + (P(6) - P(5));
  Vec3 az = (P(4) - P(0)) + (P(5) - P(1)) + (P(6) - P(2)) + (P(7) - P(3));
  return {ax, ay, az};
}

}  // namespace

double corner_jacobian(const HexMesh& m, Index h, int c) {
  Frame f = corner_frame(m, h, c);
  // The principal axes are sums of 4 edge vectors, i.e. 4x the derivative of the trilinear
  // map at the centre: Verdict divides their determinant by 4^3 = 64 (hex_jacobian).
  double d = dot(f.a, cross(f.b, f.c));
  return c < 8 ? d : d / 64.0;
}

double corner_scaled_jacobian(const HexMesh& m, Index h, int c) {
  Frame f = corner_frame(m, h, c);
  double l = norm(f.a) * norm(f.b) * norm(f.c);
  if (!(l > 0)) return 0.0;
  return dot(f.a, cross(f.b, f.c)) / l;
}

double scaled_jacobian(const HexMesh& m, Index h) {
  double s = 1.0;
  for (int c = 0; c <= 8; ++c) s = std::min(s, corner_scaled_jacobian(m, h, c));
  return s;
}

std::vector<Diagnostic> validate(const HexMesh& m, const Topology& t, size_t cap) {
  std::vector<Diagnostic> out;
  std::map<Problem, size_t> count;
  auto add = [&](Problem p, Index e, Index o, std::string msg) {
    if (count[p]++ < cap) out.push_back({p, e, o, std::move(msg)});
  };

  // Repeated nodes and duplicate hexes (same sorted node set).
  std::vector<std::pair<Hex, Index>> keys;
  reserve_huge(keys, m.hexes.size());
  for (Index h = 0; h < m.num_hexes(); ++h) {
    Hex s = m.hexes[h];
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
      add(Problem::RepeatedNode, h, kNone,
          "hex " + std::to_string(h) + " lists node " +
              std::to_string(*std::adjacent_find(s.begin(), s.end())) + " twice");
    keys.emplace_back(s, h);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      add(Problem::DuplicateHex, keys[i].second, keys[i - 1].second,
          "hex " + std::to_string(keys[i].second) + " has the same nodes as hex " +
              std::to_string(keys[i - 1].second));

  // Faces: valence and orientation. Two hexes sharing a face must traverse it in opposite
  // cyclic directions (both lists are outward for their own hex).
  for (Index f = 0; f < t.num_faces(); ++f) {
    if (t.face_valence[f] > 2) {
      add(Problem::FaceInThreeHexes, f, kNone,
          "face " + std::to_string(f) + " is shared by " + std::to_string(t.face_valence[f]) +
              " hexes");
      continue;
    }
    if (t.face_valence[f] != 2) continue;
    auto q = [&](const HexFace& hf) {
      std::array<Index, 4> r;
      for (int k = 0; k < 4; ++k) r[k] = m.hexes[hf.hex][ref::kFaces[hf.local][k]];
      return canonical_face(r);
    };
    auto a = q(t.face_hexes[f][0]), b = q(t.face_hexes[f][1]);
    // Opposite orientation: b is a reversed: a0 a3 a2 a1.
    if (!(a[0] == b[0] && a[1] == b[3] && a[2] == b[2] && a[3] == b[1]))
      add(Problem::InconsistentOrientation, t.face_hexes[f][0].hex, t.face_hexes[f][1].hex,
          "hexes " + std::to_string(t.face_hexes[f][0].hex) + " and " +
              std::to_string(t.face_hexes[f][1].hex) + " traverse their shared face " +
              std::to_string(f) + " in the same direction");
  }

  // Boundary manifoldness: each boundary edge in exactly 2 boundary quads; the boundary
  // quads around a boundary node form a single cycle (no pinch).
  // Sized by the boundary, not by the mesh: per boundary quad, its 4 edge ids and, per
  // corner, (node, its two neighbours in the quad); sorted, each edge's count is a run, and
  // each node's link a run.
  std::vector<Index> bedges;
  std::vector<std::pair<Index, std::array<Index, 2>>> links;
  bedges.reserve(4 * t.boundary_faces.size());
  links.reserve(4 * t.boundary_faces.size());
  for (Index f : t.boundary_faces) {
    auto [h, lf] = t.face_hexes[f][0];
    for (int k = 0; k < 4; ++k) {
      Index e = t.hex_edges[h][ref::face_edges(lf)[k]];
      if (e != kNone) bedges.push_back(e);
    }
    const auto& q = t.faces[f];
    for (int k = 0; k < 4; ++k) links.push_back({q[k], {q[(k + 3) % 4], q[(k + 1) % 4]}});
  }
  std::sort(bedges.begin(), bedges.end());
  for (size_t i = 0, j = 0; i < bedges.size(); i = j) {
    while (j < bedges.size() && bedges[j] == bedges[i]) ++j;
    const Index e = bedges[i], count = static_cast<Index>(j - i);
    if (t.is_boundary_edge[e] && count != 2)
      add(Problem::NonManifoldBoundaryEdge, e, kNone,
          "boundary edge " + std::to_string(e) + " (nodes " + std::to_string(t.edges[e][0]) +
              ", " + std::to_string(t.edges[e][1]) + ") lies in " + std::to_string(count) +
              " boundary quads instead of 2");
  }
  std::stable_sort(links.begin(), links.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::array<Index, 2>> L;
  for (size_t i0 = 0, i1 = 0; i0 < links.size(); i0 = i1) {
    const Index n = links[i0].first;
    L.clear();
    for (i1 = i0; i1 < links.size() && links[i1].first == n; ++i1) L.push_back(links[i1].second);
    if (L.size() < 2) continue;
    // Count connected components of the link graph (quads around n glued by shared edges).
    std::vector<Index> parent(L.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](Index i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (size_t i = 0; i < L.size(); ++i)
      for (size_t j = i + 1; j < L.size(); ++j)
        if (L[i][0] == L[j][0] || L[i][0] == L[j][1] || L[i][1] == L[j][0] ||
            L[i][1] == L[j][1])
          parent[find(i)] = find(j);
    size_t comps = 0;
    for (size_t i = 0; i < L.size(); ++i) comps += (find(i) == static_cast<Index>(i));
    if (comps > 1)
      add(Problem::PinchedBoundaryVertex, n, kNone,
          "boundary node " + std::to_string(n) + " is pinched: its boundary quads form " +
              std::to_string(comps) + " separate fans");
  }

  // Geometry: corner Jacobians.
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int c = 0; c <= 8; ++c) {
      double j = corner_jacobian(m, h, c);
      if (!(j > 0)) {
        add(Problem::NonPositiveJacobian, h, c,
            "hex " + std::to_string(h) + " has a non-positive Jacobian at " +
                (c < 8 ? "corner " + std::to_string(c) : std::string("its centre")));
        break;
      }
    }
  return out;
}

}  // namespace funsheet

namespace funsheet {

std::vector<Index> renumber_mirrored_hexes(HexMesh& mesh) {
  std::vector<Index> mirrored;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    bool all_negative = true;
    for (int c = 0; c < 8 && all_negative; ++c) all_negative = corner_jacobian(mesh, h, c) < 0;
    if (all_negative) mirrored.push_back(h);
  }
  if (mirrored.empty()) return {};
  HexMesh renumbered = mesh;
  for (Index h : mirrored) {
    const Hex& a = mesh.hexes[h];
    renumbered.hexes[h] = {a[4], a[5], a[6], a[7], a[0], a[1], a[2], a[3]};
  }
  // Accepted only if it leaves the orientation consistent (validate's face check).
  Topology t = build_topology(renumbered);
  for (const Diagnostic& d : validate(renumbered, t, 1))
    if (d.problem == Problem::InconsistentOrientation) return {};
  mesh = std::move(renumbered);
  return mirrored;
}

}  // namespace funsheet
