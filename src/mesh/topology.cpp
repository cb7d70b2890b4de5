#include "mesh/topology.hpp"

#include <algorithm>
#include <tuple>

#include "mesh/huge_pages.hpp"
#include "mesh/reference_hex.hpp"

namespace funsheet {

std::array<Index, 4> canonical_face(std::array<Index, 4> f) {
  auto it = std::min_element(f.begin(), f.end());
  std::rotate(f.begin(), it, f.end());
  return f;
}

namespace {

/// Per corner c of the reference hex: its three local edges, the corner at the other end of
/// each, and the three local faces containing it (ascending).
struct CornerTables {
  std::array<std::array<int, 3>, 8> edge{}, other{}, face{};
};
constexpr CornerTables make_corner_tables() {
  CornerTables t{};
  for (int c = 0; c < 8; ++c) {
    int ne = 0, nf = 0;
    for (int e = 0; e < 12; ++e) {
      if (ref::kEdges[e][0] == c) t.edge[c][ne] = e, t.other[c][ne++] = ref::kEdges[e][1];
      else if (ref::kEdges[e][1] == c) t.edge[c][ne] = e, t.other[c][ne++] = ref::kEdges[e][0];
    }
    for (int f = 0; f < 6; ++f)
      for (int k = 0; k < 4; ++k)
        if (ref::kFaces[f][k] == c) t.face[c][nf++] = f;
  }
  return t;
}
constexpr CornerTables kCorners = make_corner_tables();

/// Hexes at each node, ascending, each once (a hex with a repeated node is listed once).
Csr build_node_hexes(const HexMesh& m) {
  auto first_at = [](const Hex& x, int k) {
    for (int j = 0; j < k; ++j)
      if (x[j] == x[k]) return false;
    return true;
  };
  Csr c;
  c.offsets.assign(m.nodes.size() + 1, 0);
  for (const Hex& x : m.hexes)
    for (int k = 0; k < 8; ++k)
      if (first_at(x, k)) ++c.offsets[x[k] + 1];
  for (size_t i = 1; i < c.offsets.size(); ++i) c.offsets[i] += c.offsets[i - 1];
  reserve_huge(c.items, c.offsets.back());
  c.items.resize(c.offsets.back());
  std::vector<Index> fill(c.offsets.begin(), c.offsets.end() - 1);
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int k = 0; k < 8; ++k)
      if (first_at(m.hexes[h], k)) c.items[fill[m.hexes[h][k]]++] = h;
  return c;
}

/// A local edge of hex h whose smaller node is the node being numbered; b is the other.
struct EdgeRec {
  Index b, h;
  int e;
};
/// A local face of hex h whose smallest node is the node being numbered; key holds its
/// other three nodes, sorted. Faces are numbered in (key, h, f) order.
struct FaceRec {
  std::array<Index, 3> key;
  Index h;
  int f;
  bool operator<(const FaceRec& o) const {
    if (key != o.key) return key < o.key;
    if (h != o.h) return h < o.h;
    return f < o.f;
  }
};

/// Insertion sort for the usual dozen records of a node's buffer; std::sort for a node of
/// high valence (a THex mesh's tet vertices), where insertion sort would be quadratic.
template <class T, class Less>
void small_sort(std::vector<T>& v, Less less) {
  if (v.size() > 32) {
    std::sort(v.begin(), v.end(), less);
    return;
  }
  for (size_t i = 1; i < v.size(); ++i) {
    T x = v[i];
    size_t j = i;
    for (; j > 0 && less(x, v[j - 1]); --j) v[j] = v[j - 1];
    v[j] = x;
  }
}

/// The local edges and faces of a's hexes whose smallest node is a: edges keyed by their other
/// node, faces by their other three (sorted).
void collect_at(const HexMesh& m, const Topology& t, Index a, std::vector<EdgeRec>& ebuf, std::vector<FaceRec>& fbuf) {
  ebuf.clear();
  fbuf.clear();
  for (Index h : t.node_hexes[a]) {
    const Hex& hx = m.hexes[h];
    int corner = -1, count = 0;
    for (int k = 0; k < 8; ++k)
      if (hx[k] == a && count++ == 0) corner = k;
    if (count == 1) {
      // The usual case: a is at one corner; only its 3 edges and 3 faces can start at a.
      for (int i = 0; i < 3; ++i) {
        Index b = hx[kCorners.other[corner][i]];
        if (b > a) ebuf.push_back({b, h, kCorners.edge[corner][i]});
      }
      for (int i = 0; i < 3; ++i) {
        const int f = kCorners.face[corner][i];
        std::array<Index, 3> key;
        int n = 0;
        for (int k = 0; k < 4; ++k)
          if (ref::kFaces[f][k] != corner) key[n++] = hx[ref::kFaces[f][k]];
        if (key[0] < a || key[1] < a || key[2] < a) continue;
        if (key[0] > key[1]) std::swap(key[0], key[1]);
        if (key[1] > key[2]) std::swap(key[1], key[2]);
        if (key[0] > key[1]) std::swap(key[0], key[1]);
        fbuf.push_back({key, h, f});
      }
      continue;
    }
    // A repeated node: every local edge and face.
    for (int e = 0; e < 12; ++e) {
      Index u = hx[ref::kEdges[e][0]], v = hx[ref::kEdges[e][1]];
      if (std::min(u, v) == a && u != v) ebuf.push_back({std::max(u, v), h, e});
    }
    for (int f = 0; f < 6; ++f) {
      std::array<Index, 4> sorted;
      for (int k = 0; k < 4; ++k) sorted[k] = hx[ref::kFaces[f][k]];
      std::sort(sorted.begin(), sorted.end());
      if (sorted[0] == a) fbuf.push_back({{sorted[1], sorted[2], sorted[3]}, h, f});
    }
  }
}

/// Numbers the edges and faces starting at a (collect_at's), in the order of their keys: new
/// ones appended to t.edges / t.faces, and each hex's local edge or face pointed at its id.
void number_at(const HexMesh& m, Index a, std::vector<EdgeRec>& ebuf, std::vector<FaceRec>& fbuf, Topology& t) {
  small_sort(ebuf, [](const EdgeRec& x, const EdgeRec& y) { return x.b < y.b; });
  for (size_t i = 0; i < ebuf.size(); ++i) {
    const EdgeRec& r = ebuf[i];
    if (i == 0 || ebuf[i - 1].b != r.b) t.edges.push_back({a, r.b});
    t.hex_edges[r.h][r.e] = t.num_edges() - 1;
  }
  small_sort(fbuf, [](const FaceRec& x, const FaceRec& y) { return x < y; });
  for (size_t i = 0; i < fbuf.size(); ++i) {
    const FaceRec& r = fbuf[i];
    if (i == 0 || fbuf[i - 1].key != r.key) {
      std::array<Index, 4> q;
      for (int k = 0; k < 4; ++k) q[k] = m.hexes[r.h][ref::kFaces[r.f][k]];
      t.faces.push_back(q);
      t.face_hexes.push_back({HexFace{r.h, r.f}, HexFace{}});
      t.face_valence.push_back(1);
    } else {
      Index id = t.num_faces() - 1;
      if (t.face_valence[id] == 1) t.face_hexes[id][1] = HexFace{r.h, r.f};
      ++t.face_valence[id];
    }
    t.hex_faces[r.h][r.f] = t.num_faces() - 1;
  }
}

/// The hexes around each edge (CSR by edge id).
void build_edge_hexes(Index nh, Topology& t) {
  t.edge_hexes.offsets.assign(t.edges.size() + 1, 0);
  for (Index h = 0; h < nh; ++h)
    for (Index e : t.hex_edges[h])
      if (e != kNone) ++t.edge_hexes.offsets[e + 1];
  for (size_t i = 1; i < t.edge_hexes.offsets.size(); ++i) t.edge_hexes.offsets[i] += t.edge_hexes.offsets[i - 1];
  t.edge_hexes.items.resize(t.edge_hexes.offsets.back());
  std::vector<Index> fill(t.edge_hexes.offsets.begin(), t.edge_hexes.offsets.end() - 1);
  for (Index h = 0; h < nh; ++h)
    for (Index e : t.hex_edges[h])
      if (e != kNone) t.edge_hexes.items[fill[e]++] = h;
}

/// Boundary: faces in exactly one hex, and their edges and nodes.
void mark_boundary(const HexMesh& m, Topology& t) {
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
}

}  // namespace

Topology build_topology(const HexMesh& m, bool with_adjacency) {
  Topology t;
  const Index nh = m.num_hexes();
  t.node_hexes = build_node_hexes(m);
  std::array<Index, 12> no_edges;
  no_edges.fill(kNone);
  std::array<Index, 6> no_faces;
  no_faces.fill(kNone);
  reserve_huge(t.hex_edges, nh);
  reserve_huge(t.hex_faces, nh);
  t.hex_edges.assign(nh, no_edges);
  t.hex_faces.assign(nh, no_faces);
  // A hex mesh has about 3 edges and 3 faces per hex; room for 4 (the vectors grow beyond
  // that for small or unusual meshes) keeps them from being copied as they grow.
  const size_t estimate = 4 * static_cast<size_t>(nh) + 16;
  reserve_huge(t.edges, estimate);
  reserve_huge(t.faces, estimate);
  reserve_huge(t.face_hexes, estimate);
  reserve_huge(t.face_valence, estimate);
  // Edges and faces are numbered by their smallest node: for each node a, gather the local
  // edges/faces of its hexes whose smallest node is a, sort by the remaining key, dedup. So
  // edges are in lexicographic order of their (sorted) node pair, faces of their sorted
  // nodes; a face keeps the node order of its first hex in (key, hex, local face) order.
  std::vector<EdgeRec> ebuf;
  std::vector<FaceRec> fbuf;
  for (Index a = 0; a < m.num_nodes(); ++a) {
    collect_at(m, t, a, ebuf, fbuf);
    number_at(m, a, ebuf, fbuf, t);
  }
  if (with_adjacency) build_edge_hexes(nh, t);
  else t.node_hexes = Csr{};
  mark_boundary(m, t);
  return t;
}

Index find_edge(const HexMesh&, const Topology& t, Index a, Index b) {
  if (a > b) std::swap(a, b);
  const std::array<Index, 2> key{a, b};
  auto it = std::lower_bound(t.edges.begin(), t.edges.end(), key);
  return it != t.edges.end() && *it == key ? static_cast<Index>(it - t.edges.begin()) : kNone;
}

}  // namespace funsheet
