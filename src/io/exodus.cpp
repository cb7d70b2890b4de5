// Exodus II (Sandia's finite element database, netCDF underneath), through Debian's
// libexodusii (API 6.02). Written (docs/formats.md): the nodes, one element block of HEX8 per
// block (id b + 1, named "block_b"), hexes in block order with an element number map giving
// each one's index in the mesh + 1; one side set per model surface s (id s + 1, named
// "surface_s") of (element, side) pairs; one node set per entry of MeshTags::node_sets (ids
// 1.., named as given: "curve_c", "vertex_v"). Read: every element block (HEX8/HEX/HEXAHEDRON,
// 8 nodes; any other type is refused, as in the other readers), in the element number map's
// order when it is a permutation (else block order), each hex's block = its element block's
// id - 1, and the side sets as tagged quads (surface = the side set's id - 1, as written).
#include <exodusII.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>

#include "io/raw_mesh.hpp"
#include "mesh/reference_hex.hpp"

namespace funsheet::io::detail {
namespace {

// Exodus numbers a hex's sides 1..6 with its own node lists (1-based): 1: 1 2 6 5,
// 2: 2 3 7 6, 3: 3 4 8 7, 4: 1 5 8 4, 5: 1 4 3 2, 6: 5 6 7 8; on VTK's node order (the same
// as Exodus' HEX8) these are ref::kFaces 2, 1, 3, 0, 4, 5.
constexpr std::array<int, 6> kExodusSideOfFace{4, 2, 1, 3, 5, 6};
constexpr std::array<int, 6> kFaceOfExodusSide{2, 1, 3, 0, 4, 5};

/// Closes the file on every path out.
struct ExoFile {
  int id = -1;
  ~ExoFile() {
    if (id >= 0) ex_close(id);
  }
};

void check(int status, const std::string& path, const char* what) {
  if (status < 0) throw Error(path + ": Exodus II: " + what + " failed (status " + std::to_string(status) + ")");
}

std::string set_name(const std::string& s) {
  return s.substr(0, static_cast<size_t>(MAX_STR_LENGTH));
}

}  // namespace

void write_exodus(const std::string& path, const HexMesh& mesh, const MeshTags& tags) {
  ex_opts(0);  // no messages on stderr: every failure is checked and becomes one Error line
  const std::vector<int> blocks = block_ids(tags, mesh.hexes.size());
  const std::vector<int> surfaces = surface_ids(tags);
  auto block_of = [&](size_t h) { return tags.block.empty() ? 0 : tags.block[h]; };
  std::map<int, std::vector<int>> hexes_of;
  for (size_t h = 0; h < mesh.hexes.size(); ++h) hexes_of[block_of(h)].push_back(static_cast<int>(h));
  // Exodus element number (1-based, block order) of each hex.
  std::vector<int> elem_of(mesh.hexes.size()), elem_map;
  for (int b : blocks)
    for (int h : hexes_of[b]) {
      elem_map.push_back(h + 1);
      elem_of[h] = static_cast<int>(elem_map.size());
    }

  int cpu_ws = 8, io_ws = 8;
  ExoFile f;
  f.id = ex_create(path.c_str(), EX_CLOBBER, &cpu_ws, &io_ws);
  if (f.id < 0) throw Error(path + ": Exodus II: cannot create the file");
  check(ex_put_init(f.id, "funsheet hex mesh", 3, mesh.num_nodes(), mesh.num_hexes(),
                    static_cast<int64_t>(blocks.size()), static_cast<int64_t>(tags.node_sets.size()),
                    static_cast<int64_t>(surfaces.size())),
        path, "ex_put_init");
  std::vector<double> x, y, z;
  for (const Vec3& p : mesh.nodes) {
    x.push_back(p.x);
    y.push_back(p.y);
    z.push_back(p.z);
  }
  check(ex_put_coord(f.id, x.data(), y.data(), z.data()), path, "ex_put_coord");
  const char* coord_names[3] = {"x", "y", "z"};
  check(ex_put_coord_names(f.id, const_cast<char**>(coord_names)), path, "ex_put_coord_names");

  std::vector<std::string> names;
  auto put_names = [&](ex_entity_type type, const char* what) {
    std::vector<char*> p;
    for (std::string& n : names) p.push_back(n.data());
    if (!p.empty()) check(ex_put_names(f.id, type, p.data()), path, what);
    names.clear();
  };
  for (int b : blocks) {
    const std::vector<int>& hs = hexes_of[b];
    check(ex_put_elem_block(f.id, b + 1, "HEX8", static_cast<int64_t>(hs.size()), 8, 0), path, "ex_put_elem_block");
    std::vector<int> conn;
    conn.reserve(hs.size() * 8);
    for (int h : hs)
      for (Index v : mesh.hexes[h]) conn.push_back(v + 1);
    check(ex_put_elem_conn(f.id, b + 1, conn.data()), path, "ex_put_elem_conn");
    names.push_back(set_name("block_" + std::to_string(b)));
  }
  put_names(EX_ELEM_BLOCK, "ex_put_names (element blocks)");
  if (!elem_map.empty()) check(ex_put_elem_num_map(f.id, elem_map.data()), path, "ex_put_elem_num_map");

  for (int s : surfaces) {
    std::vector<int> elems, sides;
    for (const BoundaryQuad& q : tags.quads)
      if (q.surface == s) {
        elems.push_back(elem_of[q.hex]);
        sides.push_back(kExodusSideOfFace[q.face]);
      }
    check(ex_put_side_set_param(f.id, s + 1, static_cast<int64_t>(elems.size()), 0), path, "ex_put_side_set_param");
    check(ex_put_side_set(f.id, s + 1, elems.data(), sides.data()), path, "ex_put_side_set");
    names.push_back(set_name("surface_" + std::to_string(s)));
  }
  put_names(EX_SIDE_SET, "ex_put_names (side sets)");

  for (size_t k = 0; k < tags.node_sets.size(); ++k) {
    const NodeSet& ns = tags.node_sets[k];
    std::vector<int> nodes;
    for (Index v : ns.nodes) nodes.push_back(v + 1);
    const int id = static_cast<int>(k) + 1;
    check(ex_put_node_set_param(f.id, id, static_cast<int64_t>(nodes.size()), 0), path, "ex_put_node_set_param");
    if (!nodes.empty()) check(ex_put_node_set(f.id, id, nodes.data()), path, "ex_put_node_set");
    names.push_back(set_name(ns.name));
  }
  put_names(EX_NODE_SET, "ex_put_names (node sets)");
  const int id = f.id;
  f.id = -1;
  check(ex_close(id), path, "ex_close");
}

RawMesh read_exodus(const std::string& path) {
  ex_opts(0);
  int cpu_ws = 8, io_ws = 0;
  float version = 0;
  ExoFile f;
  f.id = ex_open(path.c_str(), EX_READ, &cpu_ws, &io_ws, &version);
  if (f.id < 0) throw Error(path + ": not a readable Exodus II file");
  char title[MAX_LINE_LENGTH + 1] = {};
  int dim = 0, nodes = 0, elems = 0, nblocks = 0, nnode_sets = 0, nside_sets = 0;
  check(ex_get_init(f.id, title, &dim, &nodes, &elems, &nblocks, &nnode_sets, &nside_sets), path, "ex_get_init");
  if (dim != 3) throw Error(path + ": Exodus II: " + std::to_string(dim) + "-dimensional mesh (3 expected)");
  if (nodes < 0 || elems < 0 || nblocks < 0 || nside_sets < 0) throw Error(path + ": Exodus II: negative counts");
  RawMesh raw;
  raw.node_base = 1;
  raw.cell_word = "element";
  std::vector<double> x(nodes), y(nodes), z(nodes);
  if (nodes) check(ex_get_coord(f.id, x.data(), y.data(), z.data()), path, "ex_get_coord");
  for (int i = 0; i < nodes; ++i) {
    raw.nodes.push_back({x[i], y[i], z[i]});
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
      throw Error(path + ": node " + std::to_string(i + 1) + " has a non-finite coordinate");
  }
  std::vector<int> block_ids(nblocks);
  if (nblocks) check(ex_get_elem_blk_ids(f.id, block_ids.data()), path, "ex_get_elem_blk_ids");
  int64_t elem = 0;
  for (int b : block_ids) {
    char type[MAX_STR_LENGTH + 1] = {};
    int n = 0, per = 0, attrs = 0;
    check(ex_get_elem_block(f.id, b, type, &n, &per, &attrs), path, "ex_get_elem_block");
    std::string t(type);
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::toupper(c); });
    const bool hex = t.rfind("HEX", 0) == 0 && per >= 8;
    if (!hex) {
      raw.other_volume[t.empty() ? std::string("unnamed element type") : t + " elements"] += n;
      elem += n;
      continue;
    }
    std::vector<int> conn(static_cast<size_t>(n) * per);
    if (n) check(ex_get_elem_conn(f.id, b, conn.data()), path, "ex_get_elem_conn");
    for (int e = 0; e < n; ++e) {
      Hex h;
      for (int a = 0; a < 8; ++a) {
        const int v = conn[static_cast<size_t>(e) * per + a];
        if (v < 1 || v > nodes)
          throw Error(path + ": element " + std::to_string(elem + e + 1) + ": node " + std::to_string(v) +
                      " out of range (the file has " + std::to_string(nodes) + " nodes, numbered from 1)");
        h[a] = v - 1;
      }
      raw.hexes.push_back(h);
      raw.hex_ids.push_back(elem + e + 1);
      raw.hex_tags.push_back(b);  // block id b + 1 as funsheet writes it (hex_tag_base 1)
    }
    if (per > 8) raw.notes.push_back(t + " elements read as linear hexahedra (corner nodes only)");
    elem += n;
  }
  // Mesh order: the element number map, when it is a permutation of 1..N, gives each
  // element's place (funsheet writes it so); side sets are read from the file's order below.
  std::vector<Hex> file_order = raw.hexes;
  if (!raw.hexes.empty() && static_cast<int64_t>(raw.hexes.size()) == elems) {
    std::vector<int> map(raw.hexes.size());
    if (ex_get_elem_num_map(f.id, map.data()) >= 0) {
      std::vector<char> seen(map.size(), 0);
      bool perm = true;
      for (int v : map) {
        perm = perm && v >= 1 && v <= elems && !seen[v - 1];
        if (perm) seen[v - 1] = 1;
      }
      if (perm) {
        std::vector<Hex> hexes(raw.hexes.size());
        std::vector<int64_t> tags(raw.hexes.size()), ids(raw.hexes.size());
        for (size_t e = 0; e < map.size(); ++e) {
          hexes[map[e] - 1] = raw.hexes[e];
          tags[map[e] - 1] = raw.hex_tags[e];
          ids[map[e] - 1] = raw.hex_ids[e];
        }
        raw.hexes = std::move(hexes);
        raw.hex_tags = std::move(tags);
        raw.hex_ids = std::move(ids);
      }
    }
  }
  std::vector<int> side_ids(nside_sets);
  if (nside_sets) check(ex_get_side_set_ids(f.id, side_ids.data()), path, "ex_get_side_set_ids");
  for (int s : side_ids) {
    int n = 0, df = 0;
    check(ex_get_side_set_param(f.id, s, &n, &df), path, "ex_get_side_set_param");
    std::vector<int> es(n), ss(n);
    if (n) check(ex_get_side_set(f.id, s, es.data(), ss.data()), path, "ex_get_side_set");
    for (int k = 0; k < n; ++k) {
      if (es[k] < 1 || es[k] > static_cast<int>(file_order.size()) || ss[k] < 1 || ss[k] > 6)
        throw Error(path + ": side set " + std::to_string(s) + ": (element " + std::to_string(es[k]) + ", side " +
                    std::to_string(ss[k]) + ") is not a side of a hexahedron of the file");
      const Hex& h = file_order[es[k] - 1];
      std::array<Index, 4> q;
      for (int a = 0; a < 4; ++a) q[a] = h[ref::kFaces[kFaceOfExodusSide[ss[k] - 1]][a]];
      raw.quads.push_back(q);
      raw.quad_tags.push_back(s);  // surface s - 1 (quad_tag_base 1)
    }
  }
  return raw;
}

}  // namespace funsheet::io::detail
