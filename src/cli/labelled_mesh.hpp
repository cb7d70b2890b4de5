#pragma once
// Hex meshes with their face labels (geometric association, mesh/labels.hpp) in files, for
// the operation commands (thex, pillow, extract). Convention: six integer VTK cell arrays
// "face_label_0" .. "face_label_5", array k = the label of local face k (VTK order,
// reference_hex.hpp) of each hex. A mesh without them whose tagged boundary quads
// (io/tags.hpp) cover its boundary gets the quads' surfaces; any other gets labels from its
// boundary by the feature angle (ops/node_entities.hpp: surfaces 0, 1, ...).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet::cli {

struct LabelledMesh {
  HexMesh mesh;
  FaceLabels labels;
  bool labels_from_file = false;
};

LabelledMesh read_labelled_mesh(const std::string& path, double feature_angle_deg = 30.0);

/// The end of an operation command (pillow, extract): with --json its report `j` on stdout,
/// with the output path when the operation succeeded; a refusal on stderr ("funsheet: IN:
/// message") and exit 1.
void finish_operation(nlohmann::json* j, bool ok, const std::string& in, const std::string& out,
                      const std::string& message);

/// Writes the mesh with its labels (VTK keeps them; MSH and Medit drop them).
void write_labelled_mesh(const std::string& path, const HexMesh& mesh, const FaceLabels& labels,
                         io::Fields extra = {}, bool binary = false);

}  // namespace funsheet::cli
