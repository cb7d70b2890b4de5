#include "mesh/topology.hpp"

#include <algorithm>
#include <tuple>

#include "mesh/reference_hex.hpp"

namespace funsheet {

std::array<Index, 4> canonical_face(std::array<Index, 4> f) {
  auto it = std::min_element(f.begin(), f.end());
  std::rotate(f.begin(), it, f.end());
  return f;
}

namespace {

Csr build_node_hexes(const HexMesh& m) {
  Csr c;
  c.offsets.assign(m.nodes.size() + 1, 0);
  for (const auto& h : m.hexes)
    for (Index n : h) ++c.offsets[n + 1];
  for (size_t i = 1; i < c.offsets.size(); ++i) c.offsets[i] += c.offsets[i - 1];
  c.items.resize(c.offsets.back());
  std::vector<Index> fill(c.offsets.begin(), c.offsets.end() - 1);
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (Index n : m.hexes[h])
      // A hex with a repeated node is listed once per occurrence; skip repeats.
      if (fill[n] == c.offsets[n] || c.items[fill[n] - 1] != h) c.items[fill[n]++] = h;
  // Compact rows shortened by repeated nodes.
  Csr out;
  out.offsets.assign(m.nodes.size() + 1, 0);
  out.items.reserve(c.items.size());
  for (size_t n = 0; n < m.nodes.size(); ++n) {
    for (Index k = c.offsets[n]; k < fill[n]; ++k) out.items.push_back(c.items[k]);
    out.offsets[n + 1] = static_cast<Index>(out.items.size());
  }
  return out;
}

}  // namespace

Topology build_topology(const HexMesh& m) {
  Topology t;
  const Index nh = m.num_hexes();
  t.node_hexes = build_node_hexes(m);
  t.hex_edges.assign(nh, {});
  t.hex_faces.assign(nh, {});
  for (auto& a : t.hex_edges) a.fill(kNone);
  for (auto& a : t.hex_faces) a.fill(kNone);

  // Edges and faces are numbered by their smallest node: for each node a, gather the local
  // edges/faces of its hexes whose smallest node is a, sort by the remaining key, dedup.
  std::vector<std::tuple<Index, Index, int>> ebuf;  // (other node, hex, local edge)
  std::vector<std::tuple<std::array<Index, 3>, Index, int>> fbuf;
  for (Index a = 0; a < m.num_nodes(); ++a) {
    ebuf.clear();
    fbuf.clear();
    for (Index h : t.node_hexes[a]) {
      const Hex& hx = m.hexes[h];
      for (int e = 0; e < 12; ++e) {
        Index u = hx[ref::kEdges[e][0]], v = hx[ref::kEdges[e][1]];
        if (std::min(u, v) == a && u != v) ebuf.emplace_back(std::max(u, v), h, e);
      }
      for (int f = 0; f < 6; ++f) {
        std::array<Index, 4> q;
        for (int k = 0; k < 4; ++k) q[k] = hx[ref::kFaces[f][k]];
        std::array<Index, 4> s = q;
        std::sort(s.begin(), s.end());
        if (s[0] == a) fbuf.emplace_back(std::array<Index, 3>{s[1], s[2], s[3]}, h, f);
      }
    }
    std::sort(ebuf.begin(), ebuf.end());
    for (size_t i = 0; i < ebuf.size(); ++i) {
      auto [b, h, e] = ebuf[i];
      if (i == 0 || std::get<0>(ebuf[i - 1]) != b) t.edges.push_back({a, b});
      t.hex_edges[h][e] = t.num_edges() - 1;
    }
    std::sort(fbuf.begin(), fbuf.end());
    for (size_t i = 0; i < fbuf.size(); ++i) {
      auto& [key, h, f] = fbuf[i];
      if (i == 0 || std::get<0>(fbuf[i - 1]) != key) {
        std::array<Index, 4> q;
        for (int k = 0; k < 4; ++k) q[k] = m.hexes[h][ref::kFaces[f][k]];
        t.faces.push_back(q);
        t.face_hexes.push_back({HexFace{h, f}, HexFace{}});
        t.face_valence.push_back(1);
      } else {
        Index id = t.num_faces() - 1;
        if (t.face_valence[id] == 1) t.face_hexes[id][1] = HexFace{h, f};
        ++t.face_valence[id];
      }
      t.hex_faces[h][f] = t.num_faces() - 1;
    }
  }

  // Hexes around each edge.
  t.edge_hexes.offsets.assign(t.edges.size() + 1, 0);
  for (Index h = 0; h < nh; ++h)
    for (Index e : t.hex_edges[h])
      if (e != kNone) ++t.edge_hexes.offsets[e + 1];
  for (size_t i = 1; i < t.edge_hexes.offsets.size(); ++i)
    t.edge_hexes.offsets[i] += t.edge_hexes.offsets[i - 1];
  t.edge_hexes.items.resize(t.edge_hexes.offsets.back());
  {
    std::vector<Index> fill(t.edge_hexes.offsets.begin(), t.edge_hexes.offsets.end() - 1);
    for (Index h = 0; h < nh; ++h)
      for (Index e : t.hex_edges[h])
        if (e != kNone) t.edge_hexes.items[fill[e]++] = h;
  }

  // Boundary: faces in exactly one hex, and their edges and nodes.
  t.is_boundary_face.assign(t.faces.size(), 0);
  t.is_boundary_edge.assign(t.edges.size(), 0);
  t.is_boundary_node.assign(m.nodes.size(), 0);
  for (Index f = 0; f < t.num_faces(); ++f) {
    if (t.face_valence[f] != 1) continue;
    t.boundary_faces.push_back(f);
    t.is_boundary_face[f] = 1;
    auto [h, lf] = t.face_hexes[f][0];
    for (int e : ref::face_edges(lf))
      if (t.hex_edges[h][e] != kNone) t.is_boundary_edge[t.hex_edges[h][e]] = 1;
    for (Index n : t.faces[f]) t.is_boundary_node[n] = 1;
  }
  return t;
}

Index find_edge(const HexMesh& m, const Topology& t, Index a, Index b) {
  if (a > b) std::swap(a, b);
  for (Index h : t.node_hexes[a])
    for (int e = 0; e < 12; ++e) {
      Index u = m.hexes[h][ref::kEdges[e][0]], v = m.hexes[h][ref::kEdges[e][1]];
      if ((u == a && v == b) || (u == b && v == a)) return t.hex_edges[h][e];
    }
  return kNone;
}

}  // namespace funsheet
