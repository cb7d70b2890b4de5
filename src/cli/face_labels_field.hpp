#pragma once
// Face labels (mesh/labels.hpp) in mesh files: six integer VTK cell arrays "label_face0" ..
// "label_face5" (array k = the label of local face k of ref::kFaces; the names the property
// failure dumps use too). Commands that carry the geometric association (refine, smooth)
// read them when present and write them back. MSH and Medit files carry no labels.
#include <cmath>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "mesh/labels.hpp"

namespace funsheet::cli {

inline std::string face_label_field_name(int k) { return "label_face" + std::to_string(k); }

/// The labels of `fields` (empty when the file has none of the six arrays). Throws Error
/// naming `path` when only some are present or one is malformed.
inline FaceLabels labels_from_fields(const io::Fields& fields, const HexMesh& mesh,
                                     const std::string& path) {
  std::array<const io::Field*, 6> found{};
  int count = 0;
  for (const io::Field& f : fields.cell)
    for (int k = 0; k < 6; ++k)
      if (f.name == face_label_field_name(k) && !found[k]) {
        found[k] = &f;
        ++count;
      }
  if (count == 0) return {};
  FaceLabels l(mesh.hexes.size());
  for (int k = 0; k < 6; ++k) {
    const std::string name = face_label_field_name(k);
    if (!found[k])
      throw Error(path + ": face labels incomplete: cell array \"" + name + "\" is missing");
    const io::Field& f = *found[k];
    if (f.components != 1 || f.values.size() != mesh.hexes.size())
      throw Error(path + ": cell array \"" + name + "\" must have one value per hex (has " +
                  std::to_string(f.values.size()) + " for " + std::to_string(mesh.hexes.size()) +
                  " hexes)");
    for (size_t h = 0; h < mesh.hexes.size(); ++h) {
      double v = f.values[h];
      if (!(std::abs(v) < 2e9) || v != std::floor(v))
        throw Error(path + ": cell array \"" + name + "\" holds a non-integer value at hex " +
                    std::to_string(h));
      l[h][k] = static_cast<int>(v);
    }
  }
  return l;
}

/// The six cell arrays holding `labels`.
inline std::vector<io::Field> labels_fields(const FaceLabels& labels) {
  std::vector<io::Field> out;
  for (int k = 0; k < 6; ++k) {
    io::Field f{face_label_field_name(k), {}, 1, true};
    f.values.reserve(labels.size());
    for (const auto& a : labels) f.values.push_back(a[k]);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace funsheet::cli
