#include "cli/labelled_mesh.hpp"

#include <cmath>
#include <iostream>

#include "mesh/topology.hpp"
#include "ops/node_entities.hpp"

namespace funsheet::cli {

LabelledMesh read_labelled_mesh(const std::string& path, double feature_angle_deg) {
  LabelledMesh r;
  io::Warnings warnings;
  io::Fields fields;
  r.mesh = io::read_hex_mesh(path, &warnings, &fields);
  for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
  // Six scalar cell arrays face_label_0 .. face_label_5 (VTK fields have <= 4 components).
  const io::Field* col[6] = {};
  int found = 0;
  for (const io::Field& f : fields.cell)
    for (int k = 0; k < 6; ++k)
      if (f.name == "face_label_" + std::to_string(k)) {
        col[k] = &f;
        ++found;
      }
  if (found > 0 && found < 6) throw Error(path + ": face_label_0..5: some of the 6 cell arrays are missing");
  if (found == 6) {
    r.labels.resize(r.mesh.hexes.size());
    for (int k = 0; k < 6; ++k) {
      if (col[k]->components != 1 || col[k]->values.size() != r.mesh.hexes.size())
        throw Error(path + ": cell array face_label_" + std::to_string(k) + " must have one value per hex");
      for (size_t h = 0; h < r.mesh.hexes.size(); ++h) {
        double v = col[k]->values[h];
        if (!(std::isfinite(v) && v == std::floor(v) && std::abs(v) < 2e9))
          throw Error(path + ": face_label_" + std::to_string(k) + " of hex " + std::to_string(h) +
                      " is not an integer");
        r.labels[h][k] = static_cast<int>(v);
      }
    }
    r.labels_from_file = true;
  }
  if (!r.labels_from_file) {
    Topology t = build_topology(r.mesh);
    r.labels = labels_by_feature_angle(r.mesh, t, feature_angle_deg);
  }
  return r;
}

std::vector<io::Field> face_label_fields(const FaceLabels& labels) {
  std::vector<io::Field> out;
  for (int k = 0; k < 6; ++k) {
    io::Field f{"face_label_" + std::to_string(k), {}, 1, true};
    f.values.reserve(labels.size());
    for (const auto& row : labels) f.values.push_back(row[k]);
    out.push_back(std::move(f));
  }
  return out;
}

void write_labelled_mesh(const std::string& path, const HexMesh& mesh, const FaceLabels& labels,
                         io::Fields extra, bool binary) {
  for (auto& f : face_label_fields(labels)) extra.cell.push_back(std::move(f));
  io::WriteOptions opt;
  opt.binary = binary;
  io::write_hex_mesh(path, mesh, extra, opt);
}

}  // namespace funsheet::cli
