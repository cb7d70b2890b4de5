// Gmsh MSH ASCII, versions 2.x (2.0-2.2) and 4.1. Reference: Gmsh reference manual,
// "MSH file format" (4.1) and "Legacy formats" (2.2).
//
// Decisions (tested in spec/unit/io_msh_test.cpp):
// - Node tags need not be contiguous nor sorted: they are mapped to 0-based indices in file
//   order; a tag defined twice, or an element naming an undefined tag, is an error.
// - Hexahedra: type 5; the 20-, 27-, 64- and 125-node hexahedra (17, 12, 92, 93) are read as
//   linear from their 8 corner nodes (listed first), with a warning. Tetrahedra: type 4
//   (11, 29, 30, 31 likewise). Other volume elements make a hex (tet) read fail, naming them.
// - Points, lines, triangles, quadrangles (dimension < 3) are skipped with a warning; a tet
//   read keeps triangles as tagged surface triangles. The tag is the triangle's geometric
//   (elementary) entity: MSH 4.1 the element block's entity tag, MSH 2 the second tag. It is
//   the model surface the triangle lies on, which is what the definitions need (physical
//   groups may merge several surfaces, and are absent unless the user defined them).
//   Quadrangles, likewise, are tagged boundary quads (surface = entity tag - 1, as funsheet
//   writes them; io/tags.hpp) for a caller that asks for tags, and hexes' entity tags their
//   blocks (block = entity tag - 1).
// - Binary MSH, MSH 4.0 and 3.0 are rejected with the conversion command to use.
// - Sections other than $MeshFormat, $Nodes and $Elements are skipped ($Entities,
//   $PhysicalNames, $Comments, $NodeData...).
#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

#include "io/raw_mesh.hpp"

namespace funsheet::io::detail {
namespace {

struct ElementType {
  int nodes, dim;
  const char* name;
};
ElementType element_type(int64_t t) {
  switch (t) {
    case 1: return {2, 1, "2-node lines (1)"};
    case 2: return {3, 2, "3-node triangles (2)"};
    case 3: return {4, 2, "4-node quadrangles (3)"};
    case 4: return {4, 3, "4-node tetrahedra (4)"};
    case 5: return {8, 3, "8-node hexahedra (5)"};
    case 6: return {6, 3, "6-node prisms (6)"};
    case 7: return {5, 3, "5-node pyramids (7)"};
    case 8: return {3, 1, "3-node lines (8)"};
    case 9: return {6, 2, "6-node triangles (9)"};
    case 10: return {9, 2, "9-node quadrangles (10)"};
    case 11: return {10, 3, "10-node tetrahedra (11)"};
    case 12: return {27, 3, "27-node hexahedra (12)"};
    case 13: return {18, 3, "18-node prisms (13)"};
    case 14: return {14, 3, "14-node pyramids (14)"};
    case 15: return {1, 0, "points (15)"};
    case 16: return {8, 2, "8-node quadrangles (16)"};
    case 17: return {20, 3, "20-node hexahedra (17)"};
    case 18: return {15, 3, "15-node prisms (18)"};
    case 19: return {13, 3, "13-node pyramids (19)"};
    case 20: return {9, 2, "9-node triangles (20)"};
    case 21: return {10, 2, "10-node triangles (21)"};
    case 22: return {12, 2, "12-node triangles (22)"};
    case 23: return {15, 2, "15-node triangles (23)"};
    case 24: return {15, 2, "15-node triangles (24)"};
    case 25: return {21, 2, "21-node triangles (25)"};
    case 26: return {4, 1, "4-node lines (26)"};
    case 27: return {5, 1, "5-node lines (27)"};
    case 28: return {6, 1, "6-node lines (28)"};
    case 29: return {20, 3, "20-node tetrahedra (29)"};
    case 30: return {35, 3, "35-node tetrahedra (30)"};
    case 31: return {56, 3, "56-node tetrahedra (31)"};
    case 92: return {64, 3, "64-node hexahedra (92)"};
    case 93: return {125, 3, "125-node hexahedra (93)"};
    default: return {-1, -1, nullptr};
  }
}
bool is_hex(int64_t t) { return t == 5 || t == 12 || t == 17 || t == 92 || t == 93; }
bool is_tet(int64_t t) { return t == 4 || t == 11 || t == 29 || t == 30 || t == 31; }
bool is_tri(int64_t t) { return t == 2 || t == 9 || (t >= 20 && t <= 25); }

/// Node tag -> 0-based index: dense when the tags are compact, else sorted pairs.
class TagMap {
 public:
  void build(const Text& text, const std::vector<int64_t>& tags) {
    if (tags.empty()) return;
    auto [lo, hi] = std::minmax_element(tags.begin(), tags.end());
    min_ = *lo;
    const uint64_t range = static_cast<uint64_t>(*hi) - static_cast<uint64_t>(*lo);
    if (range <= 2 * tags.size() + 1024) {
      dense_.assign(range + 1, kNone);
      for (size_t i = 0; i < tags.size(); ++i) {
        Index& slot = dense_[static_cast<size_t>(static_cast<uint64_t>(tags[i]) - static_cast<uint64_t>(min_))];
        if (slot != kNone) text.fail("node tag " + std::to_string(tags[i]) + " is defined twice");
        slot = static_cast<Index>(i);
      }
    } else {
      sparse_.reserve(tags.size());
      for (size_t i = 0; i < tags.size(); ++i) sparse_.push_back({tags[i], static_cast<Index>(i)});
      std::sort(sparse_.begin(), sparse_.end());
      for (size_t i = 1; i < sparse_.size(); ++i)
        if (sparse_[i].first == sparse_[i - 1].first)
          text.fail("node tag " + std::to_string(sparse_[i].first) + " is defined twice");
    }
  }
  Index find(int64_t tag) const {
    if (!dense_.empty() || sparse_.empty()) {
      if (tag < min_) return kNone;
      const uint64_t off = static_cast<uint64_t>(tag) - static_cast<uint64_t>(min_);  // no overflow
      return off < dense_.size() ? dense_[static_cast<size_t>(off)] : kNone;
    }
    auto it = std::lower_bound(sparse_.begin(), sparse_.end(), std::pair<int64_t, Index>{tag, INT32_MIN});
    return it != sparse_.end() && it->first == tag ? it->second : kNone;
  }

 private:
  int64_t min_ = 0;
  std::vector<Index> dense_;
  std::vector<std::pair<int64_t, Index>> sparse_;
};

struct MshParser {
  const Text& text;
  Scanner sc;
  RawMesh raw;
  int major = 0;
  TagMap tags;
  bool have_nodes = false, have_elements = false;
  int64_t higher_order = 0;

  explicit MshParser(const Text& t) : text(t), sc(t) {}

  void expect_end(std::string_view section) {
    std::string_view tok = sc.token();
    std::string want = "$End" + std::string(section);
    if (tok.empty()) sc.fail("file ends before " + want + ": truncated file");
    if (!iequals(tok, want)) sc.fail("expected " + want + ", found " + quoted(tok) + " (wrong count?)");
  }

  void mesh_format() {
    std::string_view v = sc.token();
    int64_t file_type = sc.integer("file type");
    sc.integer("data size");
    if (file_type != 0)
      sc.fail("binary MSH is not supported: convert it with `gmsh IN -save -format msh41 -o OUT.msh`");
    if (v.size() >= 1 && v[0] == '2') major = 2;
    else if (v == "4.1") major = 4;
    else
      sc.fail("MSH version " + quoted(v) + " is not supported (2.x and 4.1 are): convert it with "
              "`gmsh IN -save -format msh41 -o OUT.msh`");
    expect_end("MeshFormat");
  }

  Vec3 coordinates(int64_t tag) {
    Vec3 p;
    p.x = sc.real("x coordinate");
    p.y = sc.real("y coordinate");
    p.z = sc.real("z coordinate");
    check_finite(sc, p, tag);
    sc.skip_line();  // MSH 4.1 parametric coordinates, if any
    return p;
  }

  /// A MSH 4.1 $Nodes or $Elements header: its number of blocks and of entries (the tag range
  /// is read and not used), each checked against what the rest of the file can hold (an
  /// entry takes at least `entry_bytes`).
  std::pair<int64_t, int64_t> block_header(const std::string& noun, size_t entry_bytes) {
    const int64_t blocks = sc.integer(("number of " + noun + " blocks").c_str());
    const int64_t n = sc.integer(("number of " + noun + "s").c_str());
    sc.integer(("minimum " + noun + " tag").c_str());
    sc.integer(("maximum " + noun + " tag").c_str());
    sc.check_count(blocks, 8, noun + " blocks");
    sc.check_count(n, entry_bytes, noun + "s");
    return {blocks, n};
  }

  void nodes() {
    if (!major) sc.fail("$Nodes before $MeshFormat");
    if (have_nodes) sc.fail("second $Nodes section (only one is supported)");
    std::vector<int64_t> node_tags;
    if (major == 2) {
      int64_t n = sc.integer("number of nodes");
      sc.check_count(n, 8, "nodes");
      raw.nodes.reserve(static_cast<size_t>(n));
      node_tags.reserve(static_cast<size_t>(n));
      for (int64_t i = 0; i < n; ++i) {
        node_tags.push_back(sc.integer("node tag"));
        raw.nodes.push_back(coordinates(node_tags.back()));
      }
    } else {
      const auto [blocks, n] = block_header("node", 8);
      raw.nodes.reserve(static_cast<size_t>(n));
      node_tags.reserve(static_cast<size_t>(n));
      for (int64_t b = 0; b < blocks; ++b) {
        sc.integer("entity dimension");
        sc.integer("entity tag");
        sc.integer("parametric flag");
        int64_t k = sc.integer("number of nodes in block");
        sc.check_count(k, 8, "nodes in a block");
        if (static_cast<int64_t>(node_tags.size()) + k > n)
          sc.fail("node blocks hold more than the " + std::to_string(n) + " nodes declared (wrong count)");
        size_t first = node_tags.size();
        for (int64_t i = 0; i < k; ++i) node_tags.push_back(sc.integer("node tag"));
        for (int64_t i = 0; i < k; ++i) raw.nodes.push_back(coordinates(node_tags[first + i]));
      }
      if (static_cast<int64_t>(node_tags.size()) != n)
        sc.fail("node blocks hold " + std::to_string(node_tags.size()) + " nodes, not the " +
                std::to_string(n) + " declared (wrong count)");
    }
    expect_end("Nodes");
    tags.build(text, node_tags);
    raw.node_numbers = std::move(node_tags);
    have_nodes = true;
  }

  Index node(int64_t tag, int64_t element) {
    Index i = tags.find(tag);
    if (i == kNone)
      sc.fail("element " + std::to_string(element) + ": node " + std::to_string(tag) +
              " is not defined in $Nodes (node index out of range)");
    return i;
  }

  /// One element of type `type` (its tag already read), with its surface tag.
  void element(int64_t id, int64_t type, int64_t entity) {
    ElementType et = element_type(type);
    Index v[125];
    int k = 0;
    if (et.nodes > 0) {
      for (; k < et.nodes; ++k) v[k] = node(sc.integer("node tag"), id);
    } else {
      int64_t t;
      while (sc.line_integer(t, "node tag")) {
        if (k < 125) v[k] = node(t, id);
        ++k;
      }
    }
    if (is_hex(type)) {
      raw.hexes.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
      raw.hex_ids.push_back(id);
      raw.hex_tags.push_back(entity);  // its volume entity: block + 1 as funsheet writes it
      higher_order += type != 5;
    } else if (is_tet(type)) {
      raw.tets.push_back({v[0], v[1], v[2], v[3]});
      raw.tet_ids.push_back(id);
      higher_order += type != 4;
    } else if (is_tri(type)) {
      raw.tris.push_back({v[0], v[1], v[2]});
      raw.tri_ids.push_back(id);
      raw.tri_tags.push_back(entity >= INT32_MIN && entity <= INT32_MAX ? static_cast<int>(entity) : 0);
    } else if (type == 3) {  // 4-node quadrangle: a tagged boundary quad (entity = surface + 1)
      raw.quads.push_back({v[0], v[1], v[2], v[3]});
      raw.quad_tags.push_back(entity);
      raw.quad_name = et.name;
    } else if (et.dim >= 0 && et.dim < 3) {
      ++raw.skipped[et.name];
    } else if (et.dim == 3) {
      ++raw.other_volume[et.name];
    } else {
      ++raw.other_volume["elements of unknown type " + std::to_string(type)];
    }
  }

  void elements() {
    if (!have_nodes) sc.fail("$Elements before $Nodes");
    if (have_elements) sc.fail("second $Elements section (only one is supported)");
    if (major == 2) {
      int64_t n = sc.integer("number of elements");
      sc.check_count(n, 8, "elements");
      for (int64_t e = 0; e < n; ++e) {
        int64_t id = sc.integer("element tag");
        int64_t type = sc.integer("element type");
        int64_t ntags = sc.integer("number of tags");
        if (ntags < 0 || ntags > 64) sc.fail("element " + std::to_string(id) + ": " + std::to_string(ntags) + " tags");
        int64_t physical = 0, elementary = 0;
        for (int64_t t = 0; t < ntags; ++t) {
          int64_t v = sc.integer("element tag value");
          if (t == 0) physical = v;
          if (t == 1) elementary = v;
        }
        element(id, type, ntags >= 2 ? elementary : physical);
      }
    } else {
      const auto [blocks, n] = block_header("element", 4);
      int64_t seen = 0;
      for (int64_t b = 0; b < blocks; ++b) {
        sc.integer("entity dimension");
        int64_t entity = sc.integer("entity tag");
        int64_t type = sc.integer("element type");
        int64_t k = sc.integer("number of elements in block");
        sc.check_count(k, 4, "elements in a block");
        if (seen + k > n) sc.fail("element blocks hold more than the " + std::to_string(n) + " elements declared (wrong count)");
        if (is_hex(type)) {
          raw.hexes.reserve(raw.hexes.size() + static_cast<size_t>(k));
          raw.hex_ids.reserve(raw.hex_ids.size() + static_cast<size_t>(k));
        } else if (is_tet(type)) {
          raw.tets.reserve(raw.tets.size() + static_cast<size_t>(k));
          raw.tet_ids.reserve(raw.tet_ids.size() + static_cast<size_t>(k));
        }
        for (int64_t e = 0; e < k; ++e) element(sc.integer("element tag"), type, entity);
        seen += k;
      }
      if (seen != n)
        sc.fail("element blocks hold " + std::to_string(seen) + " elements, not the " + std::to_string(n) +
                " declared (wrong count)");
    }
    expect_end("Elements");
    have_elements = true;
  }

  RawMesh run() {
    raw.cell_word = "element";
    raw.tris_tagged = true;
    for (;;) {
      std::string_view tok = sc.token();
      if (tok.empty()) break;
      if (tok[0] != '$') sc.fail("expected a section ($Name), found " + quoted(tok));
      std::string_view name = tok.substr(1);
      if (name == "MeshFormat") mesh_format();
      else if (name == "Nodes") nodes();
      else if (name == "Elements") elements();
      else if (name == "NOD" || name == "ELM")
        sc.fail("MSH 1 is not supported (2.x and 4.1 are): convert it with `gmsh IN -save -format msh41 -o OUT.msh`");
      else {
        if (!major) sc.fail("not a Gmsh MSH file (it must start with $MeshFormat)");
        // Skip an unknown section up to its $End line.
        std::string end = "$End" + std::string(name);
        for (;;) {
          std::string_view t = sc.token();
          if (t.empty()) sc.fail("file ends before " + end + ": truncated file");
          if (t == end) break;
          sc.skip_line();
        }
      }
    }
    if (!major) text.fail("not a Gmsh MSH file (no $MeshFormat section)");
    if (!have_nodes) text.fail("no $Nodes section (truncated file?)");
    if (!have_elements) text.fail("no $Elements section (truncated file?)");
    if (higher_order) raw.notes.push_back(std::to_string(higher_order) + " higher-order elements read as linear (corner nodes only)");
    return std::move(raw);
  }
};

}  // namespace

RawMesh parse_msh(const Text& text) {
  MshParser p(text);
  return p.run();
}

// ---------------------------------------------------------------------------------------
// Writer: MSH 4.1 (default) or 2.2, ASCII. Node tags 1..N, element tags 1..E. A tet mesh's
// tagged triangles go first, one surface entity per distinct tag (MSH 2.2: physical and
// elementary tag both = the tag), then the volume elements in volume entity 1.

namespace {

/// Writes the buffered text `out` to `os` once it holds a megabyte (the writers build
/// their text in memory and hand it over in large pieces).
void flush_if_large(std::ostream& os, std::string& out) {
  if (out.size() > (1u << 20)) {
    os.write(out.data(), static_cast<std::streamsize>(out.size()));
    out.clear();
  }
}

/// "x y z" of a point.
void append_real3(std::string& out, const Vec3& p) {
  append_real(out, p.x);
  out += ' ';
  append_real(out, p.y);
  out += ' ';
  append_real(out, p.z);
}

/// A hex mesh with its tags (docs/formats.md): one surface entity per model surface s
/// (entity and physical tag s + 1, physical name "surface_s") holding its boundary quads, and
/// one volume entity per block b (tag b + 1, physical name "block_b") holding its hexes.
/// Hexes are element tags 1..H in mesh order, quads H+1.. in the order of `tags.quads`.
void write_msh_tagged(std::ostream& os, const HexMesh& mesh, const MeshTags& tags, int version) {
  const std::vector<int> blocks = block_ids(tags, mesh.hexes.size());
  const std::vector<int> surfaces = surface_ids(tags);
  auto block_of = [&](size_t h) { return tags.block.empty() ? 0 : tags.block[h]; };
  // Hexes per block and quads per surface, each list in mesh / tags order.
  std::map<int, std::vector<size_t>> hexes_of, quads_of;
  for (size_t h = 0; h < mesh.hexes.size(); ++h) hexes_of[block_of(h)].push_back(h);
  for (size_t q = 0; q < tags.quads.size(); ++q) quads_of[tags.quads[q].surface].push_back(q);
  const size_t nhex = mesh.hexes.size(), total = nhex + tags.quads.size();

  std::string out;
  auto hex_line = [&](size_t h) {
    append_int(out, int64_t(h) + 1);
    for (Index v : mesh.hexes[h]) { out += ' '; append_int(out, int64_t(v) + 1); }
    out += '\n';
    flush_if_large(os, out);
  };
  auto quad_line = [&](size_t q) {
    append_int(out, int64_t(nhex + q) + 1);
    for (Index v : tags.quads[q].nodes) { out += ' '; append_int(out, int64_t(v) + 1); }
    out += '\n';
    flush_if_large(os, out);
  };
  out += version == 41 ? "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n" : "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  out += "$PhysicalNames\n" + std::to_string(surfaces.size() + blocks.size()) + "\n";
  for (int s : surfaces) out += "2 " + std::to_string(s + 1) + " \"surface_" + std::to_string(s) + "\"\n";
  for (int b : blocks) out += "3 " + std::to_string(b + 1) + " \"block_" + std::to_string(b) + "\"\n";
  out += "$EndPhysicalNames\n";
  if (version == 41) {
    auto bbox = [&](auto&& for_each_node) {
      Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for_each_node([&](Index v) {
        const Vec3& p = mesh.nodes[v];
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
      });
      if (lo.x > hi.x) lo = hi = Vec3{};
      append_real3(out, lo); out += ' '; append_real3(out, hi);
    };
    out += "$Entities\n0 0 " + std::to_string(surfaces.size()) + " " + std::to_string(blocks.size()) + "\n";
    for (int s : surfaces) {
      append_int(out, s + 1); out += ' ';
      bbox([&](auto&& f) { for (size_t q : quads_of[s]) for (Index v : tags.quads[q].nodes) f(v); });
      out += " 1 " + std::to_string(s + 1) + " 0\n";
    }
    for (int b : blocks) {
      append_int(out, b + 1); out += ' ';
      bbox([&](auto&& f) { for (size_t h : hexes_of[b]) for (Index v : mesh.hexes[h]) f(v); });
      out += " 1 " + std::to_string(b + 1) + " 0\n";
    }
    out += "$EndEntities\n";
    // Every node in one block, on the first volume entity (Gmsh reads nodes of any entity).
    const size_t n = mesh.nodes.size();
    out += "$Nodes\n1 " + std::to_string(n) + " 1 " + std::to_string(n) + "\n";
    out += "3 " + std::to_string(blocks.empty() ? 1 : blocks.front() + 1) + " 0 " + std::to_string(n) + "\n";
    for (size_t i = 0; i < n; ++i) { append_int(out, int64_t(i) + 1); out += '\n'; flush_if_large(os, out); }
    for (const Vec3& p : mesh.nodes) { append_real3(out, p); out += '\n'; flush_if_large(os, out); }
    out += "$EndNodes\n$Elements\n";
    out += std::to_string(blocks.size() + surfaces.size()) + " " + std::to_string(total) + " 1 " +
           std::to_string(total) + "\n";
    for (int b : blocks) {
      out += "3 " + std::to_string(b + 1) + " 5 " + std::to_string(hexes_of[b].size()) + "\n";
      for (size_t h : hexes_of[b]) hex_line(h);
    }
    for (int s : surfaces) {
      out += "2 " + std::to_string(s + 1) + " 3 " + std::to_string(quads_of[s].size()) + "\n";
      for (size_t q : quads_of[s]) quad_line(q);
    }
    out += "$EndElements\n";
  } else {
    out += "$Nodes\n" + std::to_string(mesh.nodes.size()) + "\n";
    for (size_t i = 0; i < mesh.nodes.size(); ++i) {
      append_int(out, int64_t(i) + 1); out += ' ';
      append_real3(out, mesh.nodes[i]); out += '\n';
      flush_if_large(os, out);
    }
    out += "$EndNodes\n$Elements\n" + std::to_string(total) + "\n";
    // MSH 2.2: "id type 2 physical elementary nodes...", both tags the entity's.
    for (size_t h = 0; h < nhex; ++h) {
      const std::string t = std::to_string(block_of(h) + 1);
      append_int(out, int64_t(h) + 1);
      out += " 5 2 " + t + " " + t;
      for (Index v : mesh.hexes[h]) { out += ' '; append_int(out, int64_t(v) + 1); }
      out += '\n';
      flush_if_large(os, out);
    }
    for (size_t q = 0; q < tags.quads.size(); ++q) {
      const std::string t = std::to_string(tags.quads[q].surface + 1);
      append_int(out, int64_t(nhex + q) + 1);
      out += " 3 2 " + t + " " + t;
      for (Index v : tags.quads[q].nodes) { out += ' '; append_int(out, int64_t(v) + 1); }
      out += '\n';
      flush_if_large(os, out);
    }
    out += "$EndElements\n";
  }
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace

void write_msh(std::ostream& os, const HexMesh* hex, const TetMesh* tet, int version, const MeshTags* tags) {
  if (version != 41 && version != 22) throw Error("MSH version " + std::to_string(version) + " cannot be written (41 or 22)");
  if (hex && tags) return write_msh_tagged(os, *hex, *tags, version);
  const std::vector<Vec3>& nodes = hex ? hex->nodes : tet->nodes;
  const size_t nvol = hex ? hex->hexes.size() : tet->tets.size();
  const int k = hex ? 8 : 4;
  const int type = hex ? 5 : 4;
  std::vector<std::array<Index, 3>> no_tris;
  const auto& tris = tet ? tet->tagged_triangles : no_tris;
  if (tet && tet->triangle_tags.size() != tris.size())
    throw Error("tet mesh: " + std::to_string(tet->triangle_tags.size()) + " triangle tags for " +
                std::to_string(tris.size()) + " tagged triangles");
  // Triangles grouped by tag (stable within a tag).
  std::vector<size_t> order(tris.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return tet->triangle_tags[a] < tet->triangle_tags[b]; });
  std::vector<int> surface_tags;
  for (size_t i : order)
    if (surface_tags.empty() || surface_tags.back() != tet->triangle_tags[i]) surface_tags.push_back(tet->triangle_tags[i]);

  std::string out;
  const size_t total = tris.size() + nvol;
  if (version == 41) {
    out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    // Entities: every surface tag, and one volume; bounding boxes of their nodes.
    auto bbox = [&](auto&& for_each_node) {
      Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for_each_node([&](Index v) {
        const Vec3& p = nodes[v];
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
      });
      if (lo.x > hi.x) lo = hi = Vec3{};
      append_real3(out, lo); out += ' '; append_real3(out, hi);
    };
    out += "$Entities\n0 0 " + std::to_string(surface_tags.size()) + " 1\n";
    size_t pos = 0;
    for (int tag : surface_tags) {
      size_t end = pos;
      while (end < order.size() && tet->triangle_tags[order[end]] == tag) ++end;
      append_int(out, tag); out += ' ';
      bbox([&](auto&& f) { for (size_t i = pos; i < end; ++i) for (Index v : tris[order[i]]) f(v); });
      out += " 0 0\n";
      pos = end;
    }
    out += "1 ";
    bbox([&](auto&& f) { for (Index v = 0; v < static_cast<Index>(nodes.size()); ++v) f(v); });
    out += " 0 0\n$EndEntities\n";
    out += "$Nodes\n1 " + std::to_string(nodes.size()) + " 1 " + std::to_string(nodes.size()) + "\n";
    out += "3 1 0 " + std::to_string(nodes.size()) + "\n";
    for (size_t i = 0; i < nodes.size(); ++i) { append_int(out, int64_t(i) + 1); out += '\n'; flush_if_large(os, out); }
    for (const Vec3& p : nodes) { append_real3(out, p); out += '\n'; flush_if_large(os, out); }
    out += "$EndNodes\n$Elements\n";
    out += std::to_string(surface_tags.size() + 1) + " " + std::to_string(total) + " 1 " + std::to_string(total) + "\n";
    int64_t id = 1;
    pos = 0;
    for (int tag : surface_tags) {
      size_t end = pos;
      while (end < order.size() && tet->triangle_tags[order[end]] == tag) ++end;
      out += "2 " + std::to_string(tag) + " 2 " + std::to_string(end - pos) + "\n";
      for (size_t i = pos; i < end; ++i) {
        append_int(out, id++);
        for (Index v : tris[order[i]]) { out += ' '; append_int(out, int64_t(v) + 1); }
        out += '\n';
        flush_if_large(os, out);
      }
      pos = end;
    }
    out += "3 1 " + std::to_string(type) + " " + std::to_string(nvol) + "\n";
    for (size_t c = 0; c < nvol; ++c) {
      append_int(out, id++);
      for (int a = 0; a < k; ++a) { out += ' '; append_int(out, int64_t(hex ? hex->hexes[c][a] : tet->tets[c][a]) + 1); }
      out += '\n';
      flush_if_large(os, out);
    }
    out += "$EndElements\n";
  } else {
    out += "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(nodes.size()) + "\n";
    for (size_t i = 0; i < nodes.size(); ++i) {
      append_int(out, int64_t(i) + 1); out += ' ';
      append_real3(out, nodes[i]); out += '\n';
      flush_if_large(os, out);
    }
    out += "$EndNodes\n$Elements\n" + std::to_string(total) + "\n";
    int64_t id = 1;
    for (size_t i : order) {
      append_int(out, id++);
      out += " 2 2 ";
      append_int(out, tet->triangle_tags[i]); out += ' ';
      append_int(out, tet->triangle_tags[i]);
      for (Index v : tris[i]) { out += ' '; append_int(out, int64_t(v) + 1); }
      out += '\n';
      flush_if_large(os, out);
    }
    for (size_t c = 0; c < nvol; ++c) {
      append_int(out, id++);
      out += ' ' + std::to_string(type) + " 2 1 1";
      for (int a = 0; a < k; ++a) { out += ' '; append_int(out, int64_t(hex ? hex->hexes[c][a] : tet->tets[c][a]) + 1); }
      out += '\n';
      flush_if_large(os, out);
    }
    out += "$EndElements\n";
  }
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace funsheet::io::detail
