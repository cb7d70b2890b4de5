#include "fundamental/mesh_entities.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "fundamental/association.hpp"
#include "mesh/reference_hex.hpp"

namespace funsheet {

namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int i) {
    while (p[i] != i) i = p[i] = p[p[i]];
    return i;
  }
  void join(int a, int b) { p[find(a)] = find(b); }
};

std::array<Index, 4> edges_of_face(const Topology& t, Index f) {
  const HexFace& hf = t.face_hexes[f][0];
  auto le = ref::face_edges(hf.local);
  return {t.hex_edges[hf.hex][le[0]], t.hex_edges[hf.hex][le[1]], t.hex_edges[hf.hex][le[2]],
          t.hex_edges[hf.hex][le[3]]};
}

}  // namespace

ManifoldCheck check_mesh_surface(const Topology& t, const std::vector<Index>& faces_in) {
  std::vector<Index> faces = faces_in;
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  if (faces.empty()) return {false, "the face set is empty"};
  const int n = static_cast<int>(faces.size());
  std::map<Index, std::vector<int>> edge_faces;  // edge -> positions in `faces`
  for (int i = 0; i < n; ++i)
    for (Index e : edges_of_face(t, faces[i])) edge_faces[e].push_back(i);
  UnionFind uf(n);
  for (auto& [e, fs] : edge_faces) {
    if (fs.size() > 2)
      return {false, "edge " + std::to_string(e) + " is in " + std::to_string(fs.size()) +
                         " faces of the set (a 2-manifold allows at most 2)"};
    if (fs.size() == 2) uf.join(fs[0], fs[1]);
  }
  for (int i = 1; i < n; ++i)
    if (uf.find(i) != uf.find(0))
      return {false, "faces " + std::to_string(faces[0]) + " and " + std::to_string(faces[i]) +
                         " are not connected through shared edges"};
  // Fans: around each node, the set's faces joined through set edges at that node.
  std::map<Index, std::vector<int>> node_faces;
  for (int i = 0; i < n; ++i)
    for (Index v : t.faces[faces[i]]) node_faces[v].push_back(i);
  for (auto& [v, fs] : node_faces) {
    std::map<int, int> local;
    for (int i : fs) local.emplace(i, static_cast<int>(local.size()));
    UnionFind fan(fs.size());
    for (auto& [e, efs] : edge_faces) {
      if (efs.size() != 2 || (t.edges[e][0] != v && t.edges[e][1] != v)) continue;
      fan.join(local.at(efs[0]), local.at(efs[1]));
    }
    for (size_t k = 1; k < fs.size(); ++k)
      if (fan.find(static_cast<int>(k)) != fan.find(0))
        return {false, "node " + std::to_string(v) +
                           " is pinched: its faces in the set form more than one fan"};
  }
  return {true, ""};
}

ManifoldCheck check_mesh_line(const Topology& t, const std::vector<Index>& edges_in) {
  std::vector<Index> edges = edges_in;
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  if (edges.empty()) return {false, "the edge set is empty"};
  const int n = static_cast<int>(edges.size());
  std::map<Index, std::vector<int>> node_edges;
  for (int i = 0; i < n; ++i)
    for (Index v : t.edges[edges[i]]) node_edges[v].push_back(i);
  UnionFind uf(n);
  for (auto& [v, es] : node_edges) {
    if (es.size() > 2)
      return {false, "node " + std::to_string(v) + " is in " + std::to_string(es.size()) +
                         " edges of the set (a 1-manifold allows at most 2)"};
    if (es.size() == 2) uf.join(es[0], es[1]);
  }
  for (int i = 1; i < n; ++i)
    if (uf.find(i) != uf.find(0))
      return {false, "edges " + std::to_string(edges[0]) + " and " + std::to_string(edges[i]) +
                         " are not connected through shared nodes"};
  return {true, ""};
}

std::vector<Index> surface_faces(const Association& a, int s) {
  std::vector<Index> out;
  for (Index f = 0; f < static_cast<Index>(a.face_surface.size()); ++f)
    if (a.face_surface[f] == s) out.push_back(f);
  return out;
}

std::vector<Index> curve_edges(const Association& a, int c) {
  std::vector<Index> out;
  for (Index e = 0; e < static_cast<Index>(a.edge_curve.size()); ++e)
    if (a.edge_curve[e] == c) out.push_back(e);
  return out;
}

}  // namespace funsheet
