#pragma once
// Face labels (mesh/labels.hpp: the geometric association carried by operations) in mesh
// files: six integer VTK cell arrays "face_label_0" .. "face_label_5"; array k holds the
// label of local face k (ref::kFaces) of each hex. (VTK fields have <= 4 components, hence six
// scalar arrays.) MSH and Medit files carry no labels. The property failure dumps use the same
// names, so a counterexample can be passed straight to the commands.
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "mesh/labels.hpp"

namespace funsheet::io {

std::string face_label_field_name(int k);

/// The labels held by `fields` (empty when the file has none of the six arrays). Throws Error
/// naming `path` when only some are present or one is malformed.
FaceLabels labels_from_fields(const Fields& fields, const HexMesh& mesh, const std::string& path);

/// The six cell arrays holding `labels`.
std::vector<Field> face_label_fields(const FaceLabels& labels);

}  // namespace funsheet::io
