#include "cli/labelled_mesh.hpp"

#include "io/face_labels.hpp"

#include <cmath>
#include <iostream>

#include "cli/command.hpp"
#include "mesh/topology.hpp"
#include "ops/node_entities.hpp"

namespace funsheet::cli {

LabelledMesh read_labelled_mesh(const std::string& path, double feature_angle_deg) {
  LabelledMesh r;
  io::Warnings warnings;
  io::Fields fields;
  io::MeshTags tags;
  r.mesh = io::read_hex_mesh(path, &warnings, &fields, &tags);
  for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
  r.labels = io::labels_from_fields(fields, r.mesh, path);
  // Else the tagged boundary quads (generate's blocks.* and mesh.*, docs/formats.md), when
  // they cover the whole boundary.
  if (r.labels.empty() && !tags.quads.empty()) {
    Topology t = build_topology(r.mesh);
    if (tags.quads.size() == t.boundary_faces.size()) r.labels = io::labels_from_tags(r.mesh, tags);
  }
  r.labels_from_file = !r.labels.empty();
  if (!r.labels_from_file) {
    Topology t = build_topology(r.mesh);
    r.labels = labels_by_feature_angle(r.mesh, t, feature_angle_deg);
  }
  return r;
}

void write_labelled_mesh(const std::string& path, const HexMesh& mesh, const FaceLabels& labels,
                         io::Fields extra, bool binary) {
  for (auto& f : io::face_label_fields(labels)) extra.cell.push_back(std::move(f));
  io::WriteOptions opt;
  opt.binary = binary;
  io::write_hex_mesh(path, mesh, extra, opt);
}

void finish_operation(nlohmann::json* j, bool ok, const std::string& in, const std::string& out,
                      const std::string& message) {
  if (j) {
    if (ok) (*j)["output"] = out;
    std::cout << j->dump(2) << "\n";
  }
  if (!ok) {
    std::cerr << "funsheet: " << in << ": " << message << "\n";
    throw Exit{1};
  }
}

}  // namespace funsheet::cli
