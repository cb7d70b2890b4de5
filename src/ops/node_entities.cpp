#include "ops/node_entities.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mesh/reference_hex.hpp"

namespace funsheet {

std::vector<std::vector<int>> node_surface_labels(const HexMesh& mesh, const Topology& topo,
                                                  const FaceLabels& labels) {
  require_labels_match(mesh, labels, "face labels");
  std::vector<std::vector<int>> out(mesh.nodes.size());
  for (Index f : topo.boundary_faces) {
    auto [h, lf] = topo.face_hexes[f][0];
    int s = labels[h][lf];
    if (s < 0 || s >= kCutLabelBase)
      throw Error("face labels: boundary face " + std::to_string(f) + " (local face " +
                  std::to_string(lf) + " of hex " + std::to_string(h) +
                  ") carries no surface label");
    for (Index n : topo.faces[f]) out[n].push_back(s);
  }
  for (auto& v : out) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  return out;
}

namespace {
Vec3 quad_normal(const HexMesh& m, const std::array<Index, 4>& q) {
  // Twice the vector area of the quad (diagonals' cross product): robust for warped quads.
  return cross(m.nodes[q[2]] - m.nodes[q[0]], m.nodes[q[3]] - m.nodes[q[1]]);
}
}  // namespace

FaceLabels labels_by_feature_angle(const HexMesh& mesh, const Topology& topo,
                                   double feature_angle_deg) {
  FaceLabels labels = no_labels(mesh);
  const double cos_limit = std::cos(feature_angle_deg * std::numbers::pi / 180.0);
  // Boundary faces around each boundary edge (2 on a manifold boundary).
  std::vector<std::vector<Index>> edge_bfaces(topo.edges.size());
  for (Index f : topo.boundary_faces) {
    auto [h, lf] = topo.face_hexes[f][0];
    for (int e : ref::face_edges(lf)) edge_bfaces[topo.hex_edges[h][e]].push_back(f);
  }
  std::vector<int> face_surface(topo.faces.size(), kNoLabel);
  int next = 0;
  std::vector<Index> stack;
  for (Index seed : topo.boundary_faces) {
    if (face_surface[seed] != kNoLabel) continue;
    face_surface[seed] = next;
    stack.assign(1, seed);
    while (!stack.empty()) {
      Index f = stack.back();
      stack.pop_back();
      auto [h, lf] = topo.face_hexes[f][0];
      Vec3 nf = normalized(quad_normal(mesh, topo.faces[f]));
      for (int e : ref::face_edges(lf)) {
        const auto& around = edge_bfaces[topo.hex_edges[h][e]];
        if (around.size() != 2) continue;  // non-manifold boundary edge: a border, not a join
        for (Index g : around) {
          if (g == f || face_surface[g] != kNoLabel) continue;
          Vec3 ng = normalized(quad_normal(mesh, topo.faces[g]));
          if (dot(nf, ng) > cos_limit) {
            face_surface[g] = next;
            stack.push_back(g);
          }
        }
      }
    }
    ++next;
  }
  for (Index f : topo.boundary_faces) {
    auto [h, lf] = topo.face_hexes[f][0];
    labels[h][lf] = face_surface[f];
  }
  return labels;
}

}  // namespace funsheet
