#include "ops/dynamic_mesh.hpp"

#include <algorithm>

#include "mesh/reference_hex.hpp"
#include "ops/entity.hpp"

namespace funsheet {

namespace {

/// Local face of hex x with the node set `key` (sorted), or -1.
int local_face_of(const Hex& x, const std::array<Index, 4>& key) {
  for (int f = 0; f < 6; ++f) {
    std::array<Index, 4> q;
    for (int k = 0; k < 4; ++k) q[k] = x[ref::kFaces[f][k]];
    std::sort(q.begin(), q.end());
    if (q == key) return f;
  }
  return -1;
}

}  // namespace

namespace {

/// The hexes other than h holding local face f of h, found among the hexes of the face's
/// node with the fewest hexes (a hex holds the face iff it has its 4 nodes on one face).
template <class Visit>
void hexes_at_face(const DynamicHexMesh& d, Index h, int f, Visit visit) {
  std::array<Index, 4> q;
  for (int k = 0; k < 4; ++k) q[k] = d.hexes[h][ref::kFaces[f][k]];
  Index best = q[0];
  for (Index n : q)
    if (d.node_hexes[n].size() < d.node_hexes[best].size()) best = n;
  std::array<Index, 4> key = q;
  std::sort(key.begin(), key.end());
  for (Index x : d.node_hexes[best]) {
    if (x == h) continue;
    const Hex& X = d.hexes[x];
    int found = 0;
    for (Index n : q) found += std::find(X.begin(), X.end(), n) != X.end();
    if (found < 4) continue;
    int g = local_face_of(X, key);
    if (g >= 0 && !visit(HexFace{x, g})) return;
  }
}

}  // namespace

HexFace DynamicHexMesh::across(Index h, int f) const {
  HexFace out;
  hexes_at_face(*this, h, f, [&](HexFace q) {
    out = q;
    return false;
  });
  return out;
}

Index DynamicHexMesh::face_valence(Index h, int f) const {
  Index v = 1;
  hexes_at_face(*this, h, f, [&](HexFace) {
    ++v;
    return true;
  });
  return v;
}

Index DynamicHexMesh::current(Index n) const {
  while (node_rep[n] != n) n = node_rep[n];
  return n;
}

DynamicHexMesh make_dynamic(const HexMesh& m, const FaceLabels& labels) {
  const Topology t = build_topology(m);
  return make_dynamic(m, labels, t, primal_sheets(m, t));
}

DynamicHexMesh make_dynamic(const HexMesh& m, const FaceLabels& labels, const Topology& t,
                            const Sheets& S) {
  require_labels_match(m, labels, "extract");
  DynamicHexMesh d;
  const Index nn = m.num_nodes(), nh = m.num_hexes();
  d.nodes = m.nodes;
  d.node_rep.resize(nn);
  for (Index n = 0; n < nn; ++n) d.node_rep[n] = n;
  d.hexes = m.hexes;
  d.hex_alive.assign(nh, 1);
  d.labels = labels;
  d.node_hexes.resize(nn);
  for (Index n = 0; n < nn; ++n) {
    auto row = t.node_hexes[n];
    d.node_hexes[n].assign(row.begin(), row.end());
  }
  d.hex_sheet = S.hex_sheet;
  d.sheet_hexes.resize(S.count());
  d.sheet_pos.assign(nh, {kNone, kNone, kNone});
  for (Index s = 0; s < S.count(); ++s) {
    auto row = S.sheet_hexes[s];
    d.sheet_hexes[s].assign(row.begin(), row.end());
    for (Index i = 0; i < static_cast<Index>(row.size()); ++i) {
      Index h = row[i];
      for (int g = 0; g < 3; ++g)
        if (S.hex_sheet[h][g] == s) {
          d.sheet_pos[h][g] = i;
          break;
        }
    }
  }
  for (Index f : t.boundary_faces) {
    HexFace q = t.face_hexes[f][0];
    if (is_surface_label(labels[q.hex][q.local])) ++d.surface_faces[labels[q.hex][q.local]];
  }
  d.live_hexes = nh;
  d.live_sheets = S.count();
  return d;
}

HexMesh compact(const DynamicHexMesh& d, FaceLabels* labels, std::vector<Index>* node_map,
                std::vector<Index>* hex_map) {
  HexMesh out;
  const Index nn = static_cast<Index>(d.nodes.size()), nh = static_cast<Index>(d.hexes.size());
  std::vector<Index> nm(nn, kNone);
  for (Index n = 0; n < nn; ++n)
    if (d.node_rep[n] == n) nm[n] = out.add_node(d.nodes[n]);
  for (Index n = 0; n < nn; ++n) nm[n] = nm[d.current(n)];
  std::vector<Index> hm(nh, kNone);
  if (labels) labels->clear();
  for (Index h = 0; h < nh; ++h) {
    if (!d.hex_alive[h]) continue;
    Hex x = d.hexes[h];
    for (Index& n : x) n = nm[n];
    hm[h] = out.add_hex(x);
    if (labels) labels->push_back(d.labels[h]);
  }
  if (node_map) *node_map = std::move(nm);
  if (hex_map) *hex_map = std::move(hm);
  return out;
}

}  // namespace funsheet
