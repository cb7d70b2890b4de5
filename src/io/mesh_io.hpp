#pragma once
// Reading and writing meshes: VTK legacy (ASCII and binary UNSTRUCTURED_GRID), Gmsh MSH 2.2
// and 4.1 ASCII, Medit .mesh, Exodus II .exo (hex meshes). The format is chosen by the file's
// extension (.vtk, .msh, .mesh, .exo). A hex mesh may carry tags (io/tags.hpp: boundary
// quads by model surface, block ids; docs/formats.md). Readers throw funsheet::Error with one line naming the file and the problem;
// writers write to a temporary file and rename it, so a failure leaves no partial output.
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "io/tags.hpp"
#include "mesh/hex_mesh.hpp"

namespace funsheet::io {

enum class Format { Vtk, Msh, Medit, Exo };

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

// ---- Additions to the declared interface ----

/// Reads a hex mesh and, from a VTK file, its numeric point and cell arrays (other formats
/// leave `fields` empty).
HexMesh read_hex_mesh(const std::string& path, Warnings* warnings, Fields* fields);

/// And its tags (io/tags.hpp) when `tags` is not null: VTK quads with an integer cell array
/// (surface_tag preferred) and "block_id" on the hexes; MSH quadrangles by entity and hexes'
/// entities; Medit Quadrilaterals' and Hexahedra's refs; Exodus side sets and element blocks.
/// The quads are then tags, not skipped cells.
HexMesh read_hex_mesh(const std::string& path, Warnings* warnings, Fields* fields, MeshTags* tags);

/// The same readers on a file held in memory (`bytes` is the whole file, `name` names it in
/// messages). The file readers map the file and call these; the fuzz targets call them.
/// Exodus II is read only from a file (read_hex_mesh): its library opens the file itself.
HexMesh parse_hex_mesh(std::string_view bytes, Format format, const std::string& name,
                       Warnings* warnings = nullptr, Fields* fields = nullptr, MeshTags* tags = nullptr);
TetMesh parse_tet_mesh(std::string_view bytes, Format format, const std::string& name,
                       Warnings* warnings = nullptr);

struct WriteOptions {
  bool binary = false;    // VTK: BINARY (big-endian) instead of ASCII
  int msh_version = 41;   // MSH: 41 (4.1) or 22 (2.2)
};
/// Fields are written to VTK only (cell and point data); MSH, Medit and Exodus ignore them.
void write_hex_mesh(const std::string& path, const HexMesh& mesh, const Fields& fields,
                    const WriteOptions& options);
/// With tags (io/tags.hpp), in every format (docs/formats.md).
void write_hex_mesh(const std::string& path, const HexMesh& mesh, const Fields& fields,
                    const WriteOptions& options, const MeshTags& tags);
/// VTK: tets (type 10) then tagged triangles (type 5) with an int cell array "surface_tag"
/// (-1 on tets); a cell field has one value per tet, triangles get -1. Non-finite field
/// values are refused in ASCII VTK (VTK's reader cannot read them): use binary.
/// MSH: each distinct triangle tag is a surface entity. Medit: triangle refs.
void write_tet_mesh(const std::string& path, const TetMesh& mesh, const Fields& fields,
                    const WriteOptions& options);

/// Writes `path` through `body` into a temporary file in the same folder, then renames it;
/// on any exception the temporary file is removed and the exception rethrown.
void atomic_write(const std::string& path, const std::function<void(std::ostream&)>& body);
/// The same for a writer that opens the file itself: `body` gets the temporary file's name.
void atomic_write_file(const std::string& path, const std::function<void(const std::string& tmp)>& body);

}  // namespace funsheet::io
