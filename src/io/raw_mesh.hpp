#pragma once
// Internal to src/io: what a format parser hands over (nodes, cells sorted by kind, counts of
// cells it did not keep), and the checks shared by every format that turn it into a HexMesh
// or a TetMesh (paper Def. 1: every cell a hexahedron on 8 distinct nodes).
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "io/scan.hpp"
#include "io/tags.hpp"
#include "mesh/hex_mesh.hpp"

namespace funsheet::io::detail {

struct RawMesh {
  std::vector<Vec3> nodes;
  /// Cells with node indices already 0-based (file value - node_base; MSH tags are mapped to
  /// 0-based indices by the parser), each with its file-native number for messages.
  std::vector<Hex> hexes;
  std::vector<int64_t> hex_ids;
  std::vector<std::array<Index, 4>> tets;
  std::vector<int64_t> tet_ids;
  std::vector<std::array<Index, 3>> tris;
  std::vector<int64_t> tri_ids;
  std::vector<int> tri_tags;  // parallel to tris when tris_tagged
  bool tris_tagged = false;
  std::vector<std::array<Index, 2>> lines;  // feature segments (VTK_LINE), used to infer tags
  /// Quads with the file's tag of each (io/tags.hpp: surface = tag - quad_tag_base), and the
  /// file's tag of each hex (block = tag - hex_tag_base) where the format has one. Handed
  /// out as MeshTags when the caller asks; otherwise the quads are skipped cells, counted
  /// under quad_name.
  std::vector<std::array<Index, 4>> quads;
  std::vector<int64_t> quad_tags, hex_tags;
  int quad_tag_base = 1, hex_tag_base = 1;
  std::string quad_name = "quads";
  /// Volume cells that are neither hexahedra nor tetrahedra, by description, with counts.
  std::map<std::string, int64_t> other_volume;
  /// Lower-dimensional cells that were skipped, by description, with counts.
  std::map<std::string, int64_t> skipped;
  /// Quirks accepted by the parser (one warning line each, without the file name).
  std::vector<std::string> notes;

  int64_t node_base = 0;             // added to a 0-based index to print the file's value
  std::vector<int64_t> node_numbers;  // if not empty: the file's number of each node (MSH tags)
  std::string cell_word = "cell";    // how the format numbers cells in messages
};

/// How a node is numbered in the file (for messages).
inline int64_t file_node_number(const RawMesh& raw, Index i) {
  if (i >= 0 && static_cast<size_t>(i) < raw.node_numbers.size()) return raw.node_numbers[i];
  return int64_t(i) + raw.node_base;
}

/// Node index from a file value: fails (at the scanner's position) unless it fits an Index.
inline Index to_index(const Scanner& sc, int64_t v, int64_t base) {
  if (v < base || v - base > INT32_MAX - 1)
    sc.fail("node index " + std::to_string(v) + " out of range (nodes are numbered from " +
            std::to_string(base) + ")");
  return static_cast<Index>(v - base);
}

/// Fails unless the coordinates of a node are finite.
inline void check_finite(const Scanner& sc, const Vec3& p, int64_t node_number) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    sc.fail("node " + std::to_string(node_number) + " has a non-finite coordinate (" +
            std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
}

/// `tags` (may be null): the file's tagged quads and hex tags (io/tags.hpp), quads whose
/// surface would be negative left out; null: quads are skipped cells as before.
/// Hexes numbered mirrored are renumbered (mesh/validity.hpp), with one warning; their
/// indices are stored in *renumbered when given.
HexMesh to_hex_mesh(RawMesh&& raw, const std::string& name, Warnings* warnings, MeshTags* tags = nullptr,
                    std::vector<Index>* renumbered = nullptr);
TetMesh to_tet_mesh(RawMesh&& raw, const std::string& name, Warnings* warnings);

// The format parsers (vtk.cpp, msh.cpp, medit.cpp). `fields` may be null.
RawMesh parse_vtk(const Text& text, Fields* fields);
RawMesh parse_msh(const Text& text);
RawMesh parse_medit(const Text& text);
RawMesh read_exodus(const std::string& path);  // exodus.cpp: the library reads the file itself

// The format writers; `tet` is null for a hex mesh and `hex` null for a tet mesh. `tags`
// (hex meshes only, may be null) adds the boundary quads and block ids (io/tags.hpp).
void write_vtk(std::ostream& os, const HexMesh* hex, const TetMesh* tet, const Fields& fields,
               bool binary, const MeshTags* tags = nullptr);
void write_msh(std::ostream& os, const HexMesh* hex, const TetMesh* tet, int version,
               const MeshTags* tags = nullptr);
void write_medit(std::ostream& os, const HexMesh* hex, const TetMesh* tet, const MeshTags* tags = nullptr);
/// Exodus II (exodus.cpp) writes a file by name, not a stream (the library owns the file).
void write_exodus(const std::string& path, const HexMesh& hex, const MeshTags& tags);

/// Shortest decimal text that reads back to exactly the same double.
inline void append_real(std::string& out, double v) {
  char buf[32];
  auto [q, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, q);
}
inline void append_int(std::string& out, int64_t v) {
  char buf[24];
  auto [q, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, q);
}

}  // namespace funsheet::io::detail
