// The checks shared by every reader: a hex mesh file must hold only hexahedra (lower-
// dimensional cells are skipped with a warning; any other volume cell is an error), each on
// 8 distinct nodes in range (paper Def. 1). Tet meshes likewise, plus surface tags.
#include <algorithm>
#include <numeric>

#include "io/raw_mesh.hpp"
#include "mesh/validity.hpp"

namespace funsheet::io::detail {
namespace {

std::string list_counts(const std::map<std::string, int64_t>& m) {
  std::string s;
  for (const auto& [what, n] : m) {
    if (!s.empty()) s += ", ";
    s += what + ": " + std::to_string(n);
  }
  return s;
}

void emit(Warnings* w, const std::string& name, const std::string& line) {
  if (w) w->push_back(name + ": " + line);
}

/// Range and distinctness of one cell's nodes (the cell is rejected otherwise: a hex with a
/// repeated node is degenerate, not a hexahedron, and its sheets are meaningless).
template <size_t K>
void check_cell(const std::array<Index, K>& c, int64_t id, const char* kind, const RawMesh& raw,
                const std::string& name) {
  const Index n = static_cast<Index>(raw.nodes.size());
  for (size_t a = 0; a < K; ++a) {
    if (c[a] < 0 || c[a] >= n)
      throw Error(name + ": " + raw.cell_word + " " + std::to_string(id) + " (" + kind +
                  "): node " + std::to_string(int64_t(c[a]) + raw.node_base) +
                  " out of range (the file has " + std::to_string(n) + " nodes, numbered from " +
                  std::to_string(raw.node_base) + ")");
    for (size_t b = 0; b < a; ++b)
      if (c[a] == c[b])
        throw Error(name + ": " + raw.cell_word + " " + std::to_string(id) + " (" + kind +
                    ") lists node " + std::to_string(file_node_number(raw, c[a])) +
                    " twice: a " + kind + " needs " + std::to_string(K) +
                    " distinct nodes (Def. 1)");
  }
}

void warn_common(const RawMesh& raw, const std::string& name, Warnings* w) {
  for (const std::string& n : raw.notes) emit(w, name, n);
  if (!raw.skipped.empty())
    emit(w, name, "skipped lower-dimensional cells: " + list_counts(raw.skipped));
}

template <class Cells>
void warn_unreferenced(const Cells& cells, size_t num_nodes, const std::string& name,
                       Warnings* w) {
  // Unreferenced nodes are kept (node numbers, and so point data, stay aligned with the file).
  std::vector<char> used(num_nodes, 0);
  for (const auto& c : cells)
    for (Index v : c) used[v] = 1;
  size_t unused = static_cast<size_t>(std::count(used.begin(), used.end(), 0));
  if (unused)
    emit(w, name, std::to_string(unused) + " of " + std::to_string(num_nodes) +
                      " nodes belong to no cell (kept, unreferenced)");
}

/// Surface tags from feature segments: when a file lists boundary triangles and feature lines
/// but no tag array (gmsh's VTK export, e.g. the gmds/MAMBO models), the surfaces are the
/// classes of triangles joined across edges that are not feature segments. Tags 1..K in order
/// of each class's first triangle.
std::vector<int> tags_from_feature_lines(const RawMesh& raw) {
  using Key = std::array<Index, 2>;
  auto key = [](Index a, Index b) { return a < b ? Key{a, b} : Key{b, a}; };
  std::vector<Key> feature;
  feature.reserve(raw.lines.size());
  for (const auto& l : raw.lines) feature.push_back(key(l[0], l[1]));
  std::sort(feature.begin(), feature.end());
  struct Side {
    Key k;
    Index tri;
  };
  std::vector<Side> sides;
  sides.reserve(raw.tris.size() * 3);
  for (Index t = 0; t < static_cast<Index>(raw.tris.size()); ++t)
    for (int e = 0; e < 3; ++e) sides.push_back({key(raw.tris[t][e], raw.tris[t][(e + 1) % 3]), t});
  std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) { return a.k < b.k; });
  std::vector<Index> parent(raw.tris.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].k == sides[i].k) ++j;
    if (!std::binary_search(feature.begin(), feature.end(), sides[i].k))
      for (size_t a = i + 1; a < j; ++a) parent[find(sides[a].tri)] = find(sides[i].tri);
    i = j;
  }
  std::vector<int> tag(raw.tris.size()), root_tag(raw.tris.size(), 0);
  int next = 0;
  for (size_t t = 0; t < raw.tris.size(); ++t) {
    Index r = find(static_cast<Index>(t));
    if (!root_tag[r]) root_tag[r] = ++next;
    tag[t] = root_tag[r];
  }
  return tag;
}

}  // namespace

HexMesh to_hex_mesh(RawMesh&& raw, const std::string& name, Warnings* w, MeshTags* tags,
                    std::vector<Index>* renumbered) {
  // Quirk decision (mixed cells): a hex mesh file holding other volume cells (tetrahedra,
  // prisms, pyramids, ...) is rejected, naming them: dropping them would silently change the
  // domain, and the dual of a mixed mesh is not the paper's. Lower-dimensional cells (the
  // boundary quads, feature edges, corners many files list) are skipped with a warning.
  std::map<std::string, int64_t> other = raw.other_volume;
  if (!raw.tets.empty()) other["tetrahedra"] += static_cast<int64_t>(raw.tets.size());
  if (!other.empty())
    throw Error(name + ": not a hexahedral mesh: besides " + std::to_string(raw.hexes.size()) +
                " hexahedra it has " + list_counts(other) +
                " (mixed meshes are not supported: every cell must be a hexahedron)");
  if (raw.hexes.empty()) {
    std::map<std::string, int64_t> lower = raw.skipped;
    if (!raw.quads.empty()) lower[raw.quad_name] += static_cast<int64_t>(raw.quads.size());
    throw Error(name + ": empty mesh: no hexahedra" +
                (lower.empty() ? std::string() : " (only lower-dimensional cells: " + list_counts(lower) + ")"));
  }
  for (size_t h = 0; h < raw.hexes.size(); ++h) check_cell(raw.hexes[h], raw.hex_ids[h], "hexahedron", raw, name);
  if (!raw.tris.empty()) raw.skipped["triangles"] += static_cast<int64_t>(raw.tris.size());
  if (!raw.lines.empty()) raw.skipped["line segments"] += static_cast<int64_t>(raw.lines.size());
  HexMesh m;
  m.nodes = std::move(raw.nodes);
  m.hexes = std::move(raw.hexes);
  // Quirk decision (mirrored node order, gmds notch_blocks.vtk / notch_hexa.vtk): renumbered,
  // said once with the count; a tangled mesh is left as it is (validity.hpp).
  std::vector<Index> flipped = renumber_mirrored_hexes(m);
  if (!flipped.empty())
    raw.notes.push_back(std::to_string(flipped.size()) + " of " + std::to_string(m.hexes.size()) +
                        " hexes are numbered mirrored (every corner Jacobian negative): renumbered on reading "
                        "(nodes 4 5 6 7 0 1 2 3)");
  if (renumbered) *renumbered = flipped;
  // Quads are tags only when asked for and the file tags them (a tag giving a surface >= 0);
  // the others are skipped cells, as they always were.
  int64_t untagged = static_cast<int64_t>(raw.quads.size());
  if (tags) {
    *tags = {};
    if (raw.hex_tags.size() == m.hexes.size()) {
      bool ok = true;
      for (int64_t t : raw.hex_tags) ok = ok && t - raw.hex_tag_base >= 0 && t - raw.hex_tag_base < INT32_MAX;
      if (ok)
        for (int64_t t : raw.hex_tags) tags->block.push_back(static_cast<int>(t - raw.hex_tag_base));
    }
    if (raw.quad_tags.size() == raw.quads.size()) {
      std::vector<std::array<Index, 4>> quads;
      std::vector<int> surface;
      for (size_t q = 0; q < raw.quads.size(); ++q) {
        const int64_t s = raw.quad_tags[q] - raw.quad_tag_base;
        if (s < 0 || s >= kCutLabelBase) continue;  // untagged (e.g. Medit ref 0)
        quads.push_back(raw.quads[q]);
        surface.push_back(static_cast<int>(s));
      }
      untagged -= static_cast<int64_t>(quads.size());
      size_t unmatched = 0;
      tags->quads = tags_from_quads(m, quads, surface, name, &unmatched).quads;
      if (unmatched)
        raw.notes.push_back(std::to_string(unmatched) + " of " + std::to_string(quads.size()) +
                            " tagged quads are not boundary faces of the hexes: not read as tags");
    }
  }
  if (untagged) raw.skipped[raw.quad_name] += untagged;
  warn_common(raw, name, w);
  warn_unreferenced(m.hexes, m.nodes.size(), name, w);
  return m;
}

TetMesh to_tet_mesh(RawMesh&& raw, const std::string& name, Warnings* w) {
  std::map<std::string, int64_t> other = raw.other_volume;
  if (!raw.hexes.empty()) other["hexahedra"] += static_cast<int64_t>(raw.hexes.size());
  if (!other.empty())
    throw Error(name + ": not a tetrahedral mesh: besides " + std::to_string(raw.tets.size()) +
                " tetrahedra it has " + list_counts(other) +
                " (mixed meshes are not supported: every cell must be a tetrahedron)");
  if (raw.tets.empty()) throw Error(name + ": empty mesh: no tetrahedra");
  for (size_t t = 0; t < raw.tets.size(); ++t) check_cell(raw.tets[t], raw.tet_ids[t], "tetrahedron", raw, name);
  for (size_t t = 0; t < raw.tris.size(); ++t) check_cell(raw.tris[t], raw.tri_ids[t], "triangle", raw, name);
  for (const auto& l : raw.lines)
    if (l[0] < 0 || l[1] < 0 || l[0] >= static_cast<Index>(raw.nodes.size()) ||
        l[1] >= static_cast<Index>(raw.nodes.size()))
      throw Error(name + ": a line cell has a node out of range (the file has " +
                  std::to_string(raw.nodes.size()) + " nodes)");
  if (!raw.quads.empty()) raw.skipped[raw.quad_name] += static_cast<int64_t>(raw.quads.size());
  const bool infer = !raw.tris.empty() && !raw.tris_tagged && !raw.lines.empty();
  if (!infer && !raw.lines.empty()) raw.skipped["line segments"] += static_cast<int64_t>(raw.lines.size());
  warn_common(raw, name, w);
  warn_unreferenced(raw.tets, raw.nodes.size(), name, w);
  TetMesh m;
  if (!raw.tris.empty()) {
    if (raw.tris_tagged) {
      m.triangle_tags = std::move(raw.tri_tags);
    } else if (!raw.lines.empty()) {
      // Quirk decision (untagged surface triangles with feature lines): infer, and say so.
      m.triangle_tags = tags_from_feature_lines(raw);
      int k = m.triangle_tags.empty() ? 0 : *std::max_element(m.triangle_tags.begin(), m.triangle_tags.end());
      emit(w, name, "triangles carry no tag: " + std::to_string(k) +
                        " surface tags inferred from " + std::to_string(raw.lines.size()) +
                        " feature line segments");
    } else {
      // Quirk decision (untagged triangles, no feature lines): nothing tells the surfaces
      // apart, so the triangles are not read as tagged (TetMesh: unlisted = no label).
      emit(w, name, std::to_string(raw.tris.size()) +
                        " triangles carry no surface tag and no feature lines separate them: "
                        "not read as tagged triangles");
      raw.tris.clear();
    }
    m.tagged_triangles = std::move(raw.tris);
  }
  m.nodes = std::move(raw.nodes);
  m.tets = std::move(raw.tets);
  return m;
}

}  // namespace funsheet::io::detail
