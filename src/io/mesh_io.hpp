#pragma once
// Reading and writing meshes: VTK legacy (ASCII and binary UNSTRUCTURED_GRID), Gmsh MSH 2.2
// and 4.1 ASCII, Medit .mesh. The format is chosen by the file's extension (.vtk, .msh,
// .mesh). Readers throw funsheet::Error with one line naming the file and the problem;
// writers write to a temporary file and rename it, so a failure leaves no partial output.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet::io {

enum class Format { Vtk, Msh, Medit };

/// The format for a path's extension; throws Error("<path>: unknown extension ...").
Format format_from_path(const std::string& path);

/// Non-fatal findings of a reader (quirks that were accepted), one line each.
using Warnings = std::vector<std::string>;

HexMesh read_hex_mesh(const std::string& path, Warnings* warnings = nullptr);
TetMesh read_tet_mesh(const std::string& path, Warnings* warnings = nullptr);

/// A named array attached to cells or points (ParaView colours by it).
struct Field {
  std::string name;
  std::vector<double> values;  // size = count * components
  int components = 1;
  bool integer = false;        // written as int where the format has types
};
struct Fields {
  std::vector<Field> cell, point;
};

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const Fields& fields = {});
void write_tet_mesh(const std::string& path, const TetMesh& mesh, const Fields& fields = {});

/// Writes `path` through `body` into a temporary file in the same folder, then renames it;
/// on any exception the temporary file is removed and the exception rethrown.
void atomic_write(const std::string& path, const std::function<void(std::ostream&)>& body);

}  // namespace funsheet::io
