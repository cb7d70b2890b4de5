#include "io/face_labels.hpp"

#include <array>
#include <cmath>

namespace funsheet::io {

std::string face_label_field_name(int k) { return "face_label_" + std::to_string(k); }

FaceLabels labels_from_fields(const Fields& fields, const HexMesh& mesh, const std::string& path) {
  std::array<const Field*, 6> found{};
  int count = 0;
  for (const Field& f : fields.cell)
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
    const Field& f = *found[k];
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

std::vector<Field> face_label_fields(const FaceLabels& labels) {
  std::vector<Field> out;
  for (int k = 0; k < 6; ++k) {
    Field f{face_label_field_name(k), {}, 1, true};
    f.values.reserve(labels.size());
    for (const auto& a : labels) f.values.push_back(a[k]);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace funsheet::io
