// The tags written with the generator's block mesh and refined mesh (generate.hpp,
// docs/formats.md): boundary quads by model surface, each hex's block, and the node sets of
// the model's curves and vertices (Exodus II).
#include <algorithm>
#include <limits>

#include "generate/generate.hpp"
#include "model/brep.hpp"
#include "mesh/topology.hpp"
#include "ops/node_entities.hpp"

namespace funsheet::generate {
namespace {

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + d * t));
}

double curve_distance(const BRep& model, int c, const Vec3& p) {
  const auto& pts = model.curves[c].points;
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < pts.size(); ++k)
    best = std::min(best, segment_distance(p, model.points[pts[k]], model.points[pts[k + 1]]));
  if (pts.size() == 1) best = norm(p - model.points[pts[0]]);
  return best;
}

}  // namespace

io::MeshTags output_tags(const BRep& model, const HexMesh& mesh, const FaceLabels& labels, std::vector<int> block) {
  io::MeshTags tags = io::boundary_tags(mesh, labels, std::move(block));
  if (labels.empty()) return tags;
  // A node's entity is the set of model surfaces of its boundary faces (ops/node_entities):
  // two make it a curve node, three or more a vertex node. Which model curve (two surfaces
  // may meet along several) and which model vertex: the nearest one.
  Topology topo = build_topology(mesh);
  const std::vector<std::vector<int>> on = node_surface_labels(mesh, topo, labels);
  std::vector<std::vector<Index>> curve_nodes(model.curves.size()), vertex_nodes(model.vertices.size());
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    const std::vector<int>& s = on[v];
    if (s.size() < 2) continue;
    const Vec3& p = mesh.nodes[v];
    // Curves: every model curve between two of the node's surfaces, the nearest ones.
    std::vector<std::pair<double, int>> cand;
    for (size_t c = 0; c < model.curves.size(); ++c) {
      const auto& cs = model.curves[c].surfaces;
      if (std::binary_search(s.begin(), s.end(), cs[0]) && std::binary_search(s.begin(), s.end(), cs[1]))
        cand.push_back({curve_distance(model, static_cast<int>(c), p), static_cast<int>(c)});
    }
    if (s.size() == 2 && !cand.empty()) {
      auto best = std::min_element(cand.begin(), cand.end());
      curve_nodes[best->second].push_back(v);
    } else if (s.size() >= 3 && !model.vertices.empty()) {
      // A vertex node: the nearest model vertex, and the curves that end there.
      int vbest = 0;
      double dbest = std::numeric_limits<double>::infinity();
      for (size_t w = 0; w < model.vertices.size(); ++w) {
        double d = norm(p - model.points[model.vertices[w].point]);
        if (d < dbest) {
          dbest = d;
          vbest = static_cast<int>(w);
        }
      }
      vertex_nodes[vbest].push_back(v);
      for (int c : model.vertices[vbest].curves) {
        auto& cn = curve_nodes[c];
        if (std::find(cn.begin(), cn.end(), v) == cn.end()) cn.push_back(v);
      }
    }
  }
  for (size_t c = 0; c < curve_nodes.size(); ++c)
    if (!curve_nodes[c].empty()) {
      std::sort(curve_nodes[c].begin(), curve_nodes[c].end());
      tags.node_sets.push_back({"curve_" + std::to_string(c), std::move(curve_nodes[c])});
    }
  for (size_t w = 0; w < vertex_nodes.size(); ++w)
    if (!vertex_nodes[w].empty()) tags.node_sets.push_back({"vertex_" + std::to_string(w), std::move(vertex_nodes[w])});
  return tags;
}

}  // namespace funsheet::generate
