#include "io/tags.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"

namespace funsheet::io {

MeshTags boundary_tags(const HexMesh& mesh, const FaceLabels& labels, std::vector<int> block) {
  if (!labels.empty()) require_labels_match(mesh, labels, "boundary tags");
  if (!block.empty() && block.size() != mesh.hexes.size())
    throw Error("boundary tags: " + std::to_string(block.size()) + " block ids for " +
                std::to_string(mesh.hexes.size()) + " hexes");
  for (size_t h = 0; h < block.size(); ++h)
    if (block[h] < 0) throw Error("boundary tags: hex " + std::to_string(h) + " has a negative block id");
  MeshTags t;
  t.block = std::move(block);
  if (labels.empty()) return t;
  Topology topo = build_topology(mesh);
  for (Index h = 0; h < mesh.num_hexes(); ++h)
    for (int k = 0; k < 6; ++k) {
      const int l = labels[h][k];
      if (l < 0 || l >= kCutLabelBase || !topo.is_boundary_face[topo.hex_faces[h][k]]) continue;
      BoundaryQuad q;
      q.hex = h;
      q.face = k;
      for (int a = 0; a < 4; ++a) q.nodes[a] = mesh.hexes[h][ref::kFaces[k][a]];
      q.surface = l;
      t.quads.push_back(q);
    }
  return t;
}

MeshTags tags_from_quads(const HexMesh& mesh, const std::vector<std::array<Index, 4>>& quads,
                         const std::vector<int>& surface, const std::string& path, size_t* unmatched) {
  MeshTags t;
  if (quads.empty()) return t;
  Topology topo = build_topology(mesh);
  // Boundary faces by their sorted nodes (a quad may be listed in any rotation or direction).
  std::map<std::array<Index, 4>, HexFace> face_of;
  for (Index f : topo.boundary_faces) {
    std::array<Index, 4> key = topo.faces[f];
    std::sort(key.begin(), key.end());
    face_of[key] = topo.face_hexes[f][0];
  }
  for (size_t q = 0; q < quads.size(); ++q) {
    std::array<Index, 4> key = quads[q];
    std::sort(key.begin(), key.end());
    auto it = face_of.find(key);
    if (it == face_of.end() && unmatched) {
      ++*unmatched;
      continue;
    }
    if (it == face_of.end())
      throw Error(path + ": quad " + std::to_string(q) + " (nodes " + std::to_string(quads[q][0]) + " " +
                  std::to_string(quads[q][1]) + " " + std::to_string(quads[q][2]) + " " +
                  std::to_string(quads[q][3]) + ", 0-based) is not a boundary face of the hexes");
    if (surface[q] < 0 || surface[q] >= kCutLabelBase)
      throw Error(path + ": quad " + std::to_string(q) + " has surface " + std::to_string(surface[q]) +
                  " (a model surface id is 0 or more)");
    BoundaryQuad b;
    b.hex = it->second.hex;
    b.face = it->second.local;
    for (int a = 0; a < 4; ++a) b.nodes[a] = mesh.hexes[b.hex][ref::kFaces[b.face][a]];
    b.surface = surface[q];
    t.quads.push_back(b);
  }
  return t;
}

FaceLabels labels_from_tags(const HexMesh& mesh, const MeshTags& tags) {
  FaceLabels labels = no_labels(mesh);
  for (const BoundaryQuad& q : tags.quads) labels[q.hex][q.face] = q.surface;
  return labels;
}

std::vector<int> block_ids(const MeshTags& tags, size_t num_hexes) {
  if (tags.block.empty()) return num_hexes ? std::vector<int>{0} : std::vector<int>{};
  std::set<int> s(tags.block.begin(), tags.block.end());
  return {s.begin(), s.end()};
}

std::vector<int> surface_ids(const MeshTags& tags) {
  std::set<int> s;
  for (const BoundaryQuad& q : tags.quads) s.insert(q.surface);
  return {s.begin(), s.end()};
}

}  // namespace funsheet::io
