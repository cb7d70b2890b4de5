// VTK legacy UNSTRUCTURED_GRID, ASCII and BINARY (big-endian), file versions 2.0 to 5.1
// (5.x's OFFSETS/CONNECTIVITY cell layout included). Reference: "VTK File Formats", VTK
// User's Guide, legacy format section.
//
// Quirk decisions (each tested in spec/unit/io_quirks_test.cpp):
// - Empty title line (gmds several_types.vtk): accepted; the title is line 2 whatever it is.
// - Blank lines between header lines (gmds notch_hexa.vtk, hexalab canewt_hex.vtk): accepted,
//   the header after the title is read token by token.
// - 8-node cells typed VTK_TETRA (10) (hexalab 2019_symmetric_moving_frames): read as
//   hexahedra (the node count decides; VTK order), with a warning giving the count.
// - VTK_VOXEL (11): read as a hexahedron after reordering its nodes (0,1,3,2,4,5,7,6), warned.
// - Quadratic hexahedra (25, 29) / tetrahedra (24): read as linear from their corner nodes
//   (which come first), warned; the mid-side nodes stay as unreferenced nodes.
// - Other volume cells (pyramid, wedge, tetra in a hex mesh...) : rejected with counts by
//   type (gmds several_types.vtk mixes a tetra, a pyramid, a voxel and a hexahedron: rejected).
// - Vertices, lines, triangles, quads and polygons: skipped with a warning (tet meshes keep
//   triangles as tagged surface triangles, tags from an integer CELL_DATA array; a caller
//   asking for a hex mesh's tags gets its quads with that array's tags, io/tags.hpp).
// - A hex mesh's cell arrays are returned with one value per hexahedron (the values of the
//   other cells are dropped).
// - Point and cell data: numeric arrays are returned as Fields; string arrays are rejected.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <ostream>

#include "io/raw_mesh.hpp"

namespace funsheet::io::detail {
namespace {

enum class DType { I8, U8, I16, U16, I32, U32, I64, U64, F32, F64 };

size_t dsize(DType t) {
  switch (t) {
    case DType::I8: case DType::U8: return 1;
    case DType::I16: case DType::U16: return 2;
    case DType::I32: case DType::U32: case DType::F32: return 4;
    default: return 8;
  }
}
bool is_integral(DType t) { return t != DType::F32 && t != DType::F64; }

DType parse_dtype(const Scanner& sc, std::string_view tok) {
  struct Name { const char* n; DType t; };
  static const Name names[] = {
      {"char", DType::I8}, {"unsigned_char", DType::U8}, {"short", DType::I16},
      {"unsigned_short", DType::U16}, {"int", DType::I32}, {"unsigned_int", DType::U32},
      {"long", DType::I64}, {"unsigned_long", DType::U64}, {"vtkidtype", DType::I64},
      {"float", DType::F32}, {"double", DType::F64}, {"vtktypeint8", DType::I8},
      {"vtktypeuint8", DType::U8}, {"vtktypeint16", DType::I16}, {"vtktypeuint16", DType::U16},
      {"vtktypeint32", DType::I32}, {"vtktypeuint32", DType::U32}, {"vtktypeint64", DType::I64},
      {"vtktypeuint64", DType::U64}, {"vtktypefloat32", DType::F32}, {"vtktypefloat64", DType::F64}};
  for (const Name& n : names)
    if (iequals(tok, n.n)) return n.t;
  sc.fail("unsupported VTK data type " + quoted(tok) +
          (iequals(tok, "string") || iequals(tok, "bit") || iequals(tok, "utf8_string")
               ? std::string(" (only numeric arrays are read)")
               : std::string()));
}

template <class T>
T load_be(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (std::endian::native == std::endian::little) {
    if constexpr (sizeof(T) == 2) {
      uint16_t u; std::memcpy(&u, &v, 2); u = __builtin_bswap16(u); std::memcpy(&v, &u, 2);
    } else if constexpr (sizeof(T) == 4) {
      uint32_t u; std::memcpy(&u, &v, 4); u = __builtin_bswap32(u); std::memcpy(&v, &u, 4);
    } else if constexpr (sizeof(T) == 8) {
      uint64_t u; std::memcpy(&u, &v, 8); u = __builtin_bswap64(u); std::memcpy(&v, &u, 8);
    }
  }
  return v;
}

/// Reads `count` values of type `t`, calling on_int(i, v) for integral types and
/// on_real(i, v) for floating types. In binary mode the data starts at the scanner's
/// position (just after the header line's newline).
template <class OnInt, class OnReal>
void read_values(Scanner& sc, bool binary, DType t, int64_t count, const std::string& what,
                 OnInt&& on_int, OnReal&& on_real) {
  sc.check_count(count, binary ? dsize(t) : 2, what);
  const size_t n = static_cast<size_t>(count);
  if (!binary) {
    for (size_t i = 0; i < n; ++i) {
      if (is_integral(t)) on_int(i, sc.integer(what.c_str()));
      else on_real(i, sc.real(what.c_str()));
    }
    return;
  }
  const char* p = sc.take_bytes(n * dsize(t), what);
  for (size_t i = 0; i < n; ++i, p += dsize(t)) {
    switch (t) {
      case DType::I8: on_int(i, static_cast<int8_t>(*p)); break;
      case DType::U8: on_int(i, static_cast<uint8_t>(*p)); break;
      case DType::I16: on_int(i, load_be<int16_t>(p)); break;
      case DType::U16: on_int(i, load_be<uint16_t>(p)); break;
      case DType::I32: on_int(i, load_be<int32_t>(p)); break;
      case DType::U32: on_int(i, load_be<uint32_t>(p)); break;
      case DType::I64: on_int(i, load_be<int64_t>(p)); break;
      case DType::U64: {
        uint64_t u = load_be<uint64_t>(p);
        on_int(i, u > uint64_t(INT64_MAX) ? INT64_MAX : static_cast<int64_t>(u));
        break;
      }
      case DType::F32: on_real(i, static_cast<double>(load_be<float>(p))); break;
      case DType::F64: on_real(i, load_be<double>(p)); break;
    }
  }
}

/// A whole array as doubles (attribute data).
std::vector<double> read_array(Scanner& sc, bool binary, DType t, int64_t count, const std::string& what) {
  sc.check_count(count, binary ? dsize(t) : 2, what);
  std::vector<double> v(static_cast<size_t>(count));
  read_values(sc, binary, t, count, what, [&](size_t i, int64_t x) { v[i] = static_cast<double>(x); },
              [&](size_t i, double x) { v[i] = x; });
  return v;
}

int64_t positive_count(Scanner& sc, const char* what) {
  int64_t n = sc.integer(what);
  if (n < 0) sc.fail(std::string("negative ") + what + " " + std::to_string(n));
  return n;
}

/// In binary files the data follows the header line's newline.
void end_header_line(Scanner& sc, bool binary) {
  if (binary) sc.skip_line();
}

/// VTK 5.x array metadata (METADATA, then COMPONENT_NAMES / INFORMATION lines): ends at a
/// blank line. Called with the scanner just after the METADATA keyword.
void skip_metadata(Scanner& sc) {
  sc.skip_line();
  while (sc.remaining() > 0) {
    std::string_view l = sc.line();
    while (!l.empty() && is_blank(l.front())) l.remove_prefix(1);
    if (l.empty()) break;
  }
}

bool starts_with_ci(const Scanner& sc, std::string_view word) {
  if (sc.remaining() < word.size()) return false;
  return iequals(std::string_view(sc.pos(), word.size()), word);
}

struct CellList {
  std::vector<int64_t> offsets{0};
  std::vector<Index> conn;
  std::vector<int32_t> types;
  int64_t count() const { return static_cast<int64_t>(offsets.size()) - 1; }
};

std::string cell_type_name(int32_t t) {
  switch (t) {
    case 1: return "VTK_VERTEX (1)";
    case 2: return "VTK_POLY_VERTEX (2)";
    case 3: return "VTK_LINE (3)";
    case 4: return "VTK_POLY_LINE (4)";
    case 5: return "VTK_TRIANGLE (5)";
    case 6: return "VTK_TRIANGLE_STRIP (6)";
    case 7: return "VTK_POLYGON (7)";
    case 8: return "VTK_PIXEL (8)";
    case 9: return "VTK_QUAD (9)";
    case 10: return "VTK_TETRA (10)";
    case 11: return "VTK_VOXEL (11)";
    case 12: return "VTK_HEXAHEDRON (12)";
    case 13: return "VTK_WEDGE (13)";
    case 14: return "VTK_PYRAMID (14)";
    case 15: return "VTK_PENTAGONAL_PRISM (15)";
    case 16: return "VTK_HEXAGONAL_PRISM (16)";
    case 42: return "VTK_POLYHEDRON (42)";
    default: return "VTK cell type " + std::to_string(t);
  }
}
/// Cell types of dimension < 3 (vertices, lines, surface cells, linear and higher order).
bool lower_dimensional(int32_t t) {
  switch (t) {
    case 1: case 2: case 3: case 4: case 5: case 6: case 7: case 8: case 9:
    case 21: case 22: case 23: case 28: case 30: case 34: case 35: case 36:
    case 68: case 69: case 70: case 75: case 76: case 77:
      return true;
    default:
      return false;
  }
}

/// Attribute blocks after CELL_DATA n / POINT_DATA n, until the next section.
void read_attributes(Scanner& sc, bool binary, int64_t n, std::vector<Field>& out) {
  for (;;) {
    std::string_view kw = sc.peek_token();
    if (kw.empty() || iequals(kw, "CELL_DATA") || iequals(kw, "POINT_DATA") || iequals(kw, "POINTS") ||
        iequals(kw, "CELLS") || iequals(kw, "CELL_TYPES"))
      return;
    sc.token();
    if (iequals(kw, "SCALARS")) {
      std::string name(sc.token());
      DType t = parse_dtype(sc, sc.token());
      int64_t comps = 1, v = 0;
      if (sc.line_integer(v, "number of components")) comps = v;
      if (comps < 1 || comps > 4) sc.fail("SCALARS " + quoted(name) + ": " + std::to_string(comps) + " components (1 to 4 allowed)");
      sc.skip_line();
      if (!binary) sc.skip_ws();
      if (starts_with_ci(sc, "LOOKUP_TABLE")) {
        sc.token();
        sc.token();
        end_header_line(sc, binary);
      }
      out.push_back({name, read_array(sc, binary, t, count_product(n, comps), "SCALARS " + name), int(comps), is_integral(t)});
    } else if (iequals(kw, "VECTORS") || iequals(kw, "NORMALS") || iequals(kw, "TENSORS") ||
               iequals(kw, "TENSORS6") || iequals(kw, "GLOBAL_IDS") || iequals(kw, "PEDIGREE_IDS")) {
      std::string name(sc.token());
      DType t = parse_dtype(sc, sc.token());
      int comps = iequals(kw, "TENSORS") ? 9 : iequals(kw, "TENSORS6") ? 6 : (kw.size() > 9 ? 1 : 3);
      if (iequals(kw, "GLOBAL_IDS") || iequals(kw, "PEDIGREE_IDS")) comps = 1;
      end_header_line(sc, binary);
      out.push_back({name, read_array(sc, binary, t, count_product(n, comps), std::string(kw) + " " + name), comps, is_integral(t)});
    } else if (iequals(kw, "TEXTURE_COORDINATES")) {
      std::string name(sc.token());
      int64_t dim = sc.integer("texture dimension");
      if (dim < 1 || dim > 3) sc.fail("TEXTURE_COORDINATES dimension " + std::to_string(dim));
      DType t = parse_dtype(sc, sc.token());
      end_header_line(sc, binary);
      out.push_back({name, read_array(sc, binary, t, count_product(n, dim), "TEXTURE_COORDINATES " + name), int(dim), false});
    } else if (iequals(kw, "COLOR_SCALARS")) {
      std::string name(sc.token());
      int64_t k = sc.integer("number of colour values");
      if (k < 1 || k > 4) sc.fail("COLOR_SCALARS with " + std::to_string(k) + " values");
      end_header_line(sc, binary);
      out.push_back({name, read_array(sc, binary, binary ? DType::U8 : DType::F32, count_product(n, k), "COLOR_SCALARS " + name), int(k), false});
    } else if (iequals(kw, "LOOKUP_TABLE")) {
      sc.token();
      int64_t k = positive_count(sc, "lookup table size");
      end_header_line(sc, binary);
      read_array(sc, binary, binary ? DType::U8 : DType::F32, count_product(4, k), "LOOKUP_TABLE");
    } else if (iequals(kw, "FIELD")) {
      sc.token();
      int64_t arrays = positive_count(sc, "number of FIELD arrays");
      sc.check_count(arrays, 8, "FIELD arrays");
      for (int64_t a = 0; a < arrays; ++a) {
        std::string name(sc.token());
        if (iequals(name, "METADATA")) {  // VTK 5.x: may follow an array
          skip_metadata(sc);
          --a;
          continue;
        }
        int64_t comps = positive_count(sc, "number of components");
        int64_t tuples = positive_count(sc, "number of tuples");
        DType t = parse_dtype(sc, sc.token());
        end_header_line(sc, binary);
        if (comps == 0 || tuples == 0) continue;
        if (comps > 1 << 20) sc.fail("FIELD array " + quoted(name) + " with " + std::to_string(comps) + " components");
        std::vector<double> v = read_array(sc, binary, t, count_product(comps, tuples), "FIELD array " + name);
        if (tuples == n) out.push_back({name, std::move(v), int(comps), is_integral(t)});
      }
    } else if (iequals(kw, "METADATA")) {
      skip_metadata(sc);
    } else {
      sc.fail("unexpected keyword " + quoted(kw) + " in point or cell data" +
              (sc.remaining() == 0 ? " at the end of the file: truncated file" : ""));
    }
  }
}

/// Lines 1-3 and the DATASET line: whether the file is binary. A file without a title line
/// (line 2 already holds ASCII/BINARY) is read with a note.
bool read_header(const Text& text, Scanner& sc, RawMesh& raw) {
  std::string_view magic = sc.line();
  if (magic.size() < 14 || !iequals(magic.substr(0, 14), "# vtk DataFile"))
    text.fail("not a VTK legacy file (line 1 should start with '# vtk DataFile Version')");
  std::string_view title = sc.line();
  std::string_view mode = sc.token();
  bool binary = false;
  if (iequals(mode, "BINARY")) binary = true;
  else if (!iequals(mode, "ASCII")) {
    if ((iequals(title, "ASCII") || iequals(title, "BINARY")) && iequals(mode, "DATASET")) {
      binary = iequals(title, "BINARY");
      raw.notes.push_back("no title line (line 2 is " + std::string(title) + ")");
      sc.set_pos(mode.data());
    } else {
      sc.fail("expected ASCII or BINARY, found " + quoted(mode));
    }
  }
  std::string_view kw = sc.token();
  if (!iequals(kw, "DATASET")) sc.fail("expected DATASET, found " + quoted(kw));
  std::string_view dataset = sc.token();
  if (!iequals(dataset, "UNSTRUCTURED_GRID"))
    sc.fail("DATASET " + quoted(dataset) + " is not supported (only UNSTRUCTURED_GRID)");
  sc.skip_line();
  return binary;
}

void read_points(Scanner& sc, bool binary, RawMesh& raw) {
  int64_t n = positive_count(sc, "number of points");
  DType t = parse_dtype(sc, sc.token());
  end_header_line(sc, binary);
  sc.check_count(n, binary ? 3 * dsize(t) : 6, "points");
  raw.nodes.resize(static_cast<size_t>(n));
  auto set = [&](size_t i, double v) {
    Vec3& p = raw.nodes[i / 3];
    (i % 3 == 0 ? p.x : i % 3 == 1 ? p.y : p.z) = v;
  };
  read_values(sc, binary, t, count_product(3, n), "point coordinates",
              [&](size_t i, int64_t v) { set(i, static_cast<double>(v)); }, set);
  for (int64_t i = 0; i < n; ++i) check_finite(sc, raw.nodes[i], i);
}

/// VTK 5.x: CELLS <offsets> <connectivity>, then two typed arrays.
void read_cells_vtk5(Scanner& sc, bool binary, int64_t n, int64_t size, CellList& cells) {
  sc.token();
  DType ot = parse_dtype(sc, sc.token());
  end_header_line(sc, binary);
  if (n < 1) sc.fail("CELLS with " + std::to_string(n) + " offsets (at least 1)");
  sc.check_count(n, binary ? dsize(ot) : 2, "cell offsets");
  cells.offsets.assign(static_cast<size_t>(n), 0);
  read_values(sc, binary, ot, n, "cell offsets", [&](size_t i, int64_t v) { cells.offsets[i] = v; },
              [&](size_t, double) { sc.fail("cell offsets must be integers"); });
  for (int64_t i = 0; i < n; ++i)
    if ((i == 0 && cells.offsets[0] != 0) || (i > 0 && cells.offsets[i] < cells.offsets[i - 1]) ||
        cells.offsets[i] > size)
      sc.fail("cell offsets are not increasing from 0 to " + std::to_string(size) + " (offset " + std::to_string(i) +
              " is " + std::to_string(cells.offsets[i]) + ")");
  if (cells.offsets.back() != size)
    sc.fail("last cell offset " + std::to_string(cells.offsets.back()) + " differs from the connectivity size " +
            std::to_string(size));
  std::string_view ck = sc.token();
  if (!iequals(ck, "CONNECTIVITY")) sc.fail("expected CONNECTIVITY, found " + quoted(ck));
  DType ct = parse_dtype(sc, sc.token());
  end_header_line(sc, binary);
  sc.check_count(size, binary ? dsize(ct) : 2, "connectivity entries");
  cells.conn.resize(static_cast<size_t>(size));
  read_values(sc, binary, ct, size, "cell connectivity", [&](size_t i, int64_t v) { cells.conn[i] = to_index(sc, v, 0); },
              [&](size_t, double) { sc.fail("cell connectivity must be integers"); });
}

/// Legacy: `size` integers, each cell as its node count followed by its nodes; `count_at(used)`
/// reads the integer at position `used`, `node_at(used)` a node index there.
template <class CountAt, class NodeAt>
void read_cell_counts(Scanner& sc, int64_t n, int64_t size, CellList& cells, CountAt&& count_at, NodeAt&& node_at,
                      bool binary) {
  int64_t used = 0;
  for (int64_t c = 0; c < n; ++c) {
    if (binary && used >= size)
      sc.fail("CELLS " + std::to_string(n) + " " + std::to_string(size) + ": the integers end at cell " +
              std::to_string(c) + " (wrong count)");
    int64_t k = count_at(used);
    if (k < 0 || k > size - used - 1)
      sc.fail("cell " + std::to_string(c) + " has " + std::to_string(k) + " nodes: more than the CELLS size " +
              std::to_string(size) + " allows (wrong count)");
    for (int64_t a = 0; a < k; ++a) cells.conn.push_back(node_at(used + 1 + a));
    used += 1 + k;
    cells.offsets.push_back(static_cast<int64_t>(cells.conn.size()));
  }
  if (used != size)
    sc.fail("CELLS size " + std::to_string(size) + " does not match the " + std::to_string(used) + " integers of its " +
            std::to_string(n) + " cells (wrong count)");
}

void read_cells_legacy(Scanner& sc, bool binary, int64_t n, int64_t size, CellList& cells) {
  sc.check_count(size, binary ? 4 : 2, "CELLS integers");
  if (n > size) sc.fail("CELLS " + std::to_string(n) + " " + std::to_string(size) + ": more cells than integers");
  cells.offsets.reserve(static_cast<size_t>(n) + 1);
  cells.conn.reserve(static_cast<size_t>(size - n));
  if (!binary) {
    read_cell_counts(
        sc, n, size, cells, [&](int64_t) { return sc.integer("node count of a cell"); },
        [&](int64_t) { return to_index(sc, sc.integer("node index"), 0); }, false);
  } else {
    const char* p = sc.take_bytes(static_cast<size_t>(size) * 4, "CELLS data");
    read_cell_counts(
        sc, n, size, cells, [&](int64_t at) { return static_cast<int64_t>(load_be<int32_t>(p + 4 * at)); },
        [&](int64_t at) { return to_index(sc, load_be<int32_t>(p + 4 * at), 0); }, true);
  }
}

void read_cells(Scanner& sc, bool binary, CellList& cells) {
  int64_t n = positive_count(sc, "number of cells");
  int64_t size = positive_count(sc, "CELLS size");
  end_header_line(sc, binary);
  if (!binary) sc.skip_ws();
  if (starts_with_ci(sc, "OFFSETS"))
    read_cells_vtk5(sc, binary, n, size, cells);
  else
    read_cells_legacy(sc, binary, n, size, cells);
}

void read_cell_types(Scanner& sc, bool binary, CellList& cells) {
  int64_t n = positive_count(sc, "number of cell types");
  if (n != cells.count())
    sc.fail("CELL_TYPES " + std::to_string(n) + " differs from the " + std::to_string(cells.count()) +
            " cells of CELLS (wrong count)");
  end_header_line(sc, binary);
  cells.types.assign(static_cast<size_t>(n), 0);
  read_values(sc, binary, DType::I32, n, "cell type", [&](size_t i, int64_t v) {
    if (v < 0 || v > 1000) sc.fail("invalid cell type " + std::to_string(v));
    cells.types[i] = static_cast<int32_t>(v);
  }, [](size_t, double) {});
}

/// Classifies the cells (see the quirk decisions at the top of this file); returns the ids
/// of the quad cells.
std::vector<int64_t> classify_cells(const Text& text, const CellList& cells, RawMesh& raw) {
  int64_t tetra_typed_hexes = 0, voxels = 0, quadratic = 0;
  std::vector<int64_t> quad_cells;
  for (int64_t c = 0; c < cells.count(); ++c) {
    const Index* v = cells.conn.data() + cells.offsets[c];
    const int64_t k = cells.offsets[c + 1] - cells.offsets[c];
    const int32_t t = cells.types[c];
    auto wrong_count = [&] {
      text.fail("cell " + std::to_string(c) + " is a " + cell_type_name(t) + " with " + std::to_string(k) + " nodes");
    };
    auto add_hex = [&](const int* order) {
      Hex h;
      for (int a = 0; a < 8; ++a) h[a] = v[order[a]];
      raw.hexes.push_back(h);
      raw.hex_ids.push_back(c);
    };
    static const int identity[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    static const int voxel_order[8] = {0, 1, 3, 2, 4, 5, 7, 6};
    switch (t) {
      case 12:
        if (k != 8) wrong_count();
        add_hex(identity);
        break;
      case 10:
        if (k == 8) {
          ++tetra_typed_hexes;
          add_hex(identity);
        } else if (k == 4) {
          raw.tets.push_back({v[0], v[1], v[2], v[3]});
          raw.tet_ids.push_back(c);
        } else {
          wrong_count();
        }
        break;
      case 11:
        if (k != 8) wrong_count();
        ++voxels;
        add_hex(voxel_order);
        break;
      case 25: case 29:
        if (k != (t == 25 ? 20 : 27)) wrong_count();
        ++quadratic;
        add_hex(identity);
        break;
      case 24:
        if (k != 10) wrong_count();
        ++quadratic;
        raw.tets.push_back({v[0], v[1], v[2], v[3]});
        raw.tet_ids.push_back(c);
        break;
      case 5:
        if (k != 3) wrong_count();
        raw.tris.push_back({v[0], v[1], v[2]});
        raw.tri_ids.push_back(c);
        break;
      case 3:
        if (k != 2) wrong_count();
        raw.lines.push_back({v[0], v[1]});
        break;
      case 9:  // a boundary quad: tagged by surface_tag (io/tags.hpp) or skipped (to_hex_mesh)
        if (k != 4) wrong_count();
        raw.quads.push_back({v[0], v[1], v[2], v[3]});
        quad_cells.push_back(c);
        break;
      default:
        if (lower_dimensional(t)) ++raw.skipped[cell_type_name(t)];
        else ++raw.other_volume[cell_type_name(t)];
    }
  }
  if (tetra_typed_hexes)
    raw.notes.push_back(std::to_string(tetra_typed_hexes) +
                        " cells typed VTK_TETRA (10) have 8 nodes: read as hexahedra");
  if (voxels) raw.notes.push_back(std::to_string(voxels) + " VTK_VOXEL (11) cells read as hexahedra (nodes reordered)");
  if (quadratic)
    raw.notes.push_back(std::to_string(quadratic) + " quadratic cells read as linear (corner nodes only)");
  return quad_cells;
}

/// Surface tags of triangles and quads, and hexes' blocks, from the cell arrays; a hex mesh's
/// cell arrays are then handed out per hex.
void attach_cell_fields(const CellList& cells, const std::vector<int64_t>& quad_cells, Fields& fields, RawMesh& raw) {
  // Triangles: an integer cell array with one component. Preferred names first (meshio,
  // gmsh, Medit conventions), else the first such array.
  const Field* tag_field = nullptr;
  for (const char* pref : {"surface_tag", "gmsh:geometrical", "gmsh:physical", "medit:ref", "CellEntityIds", "tag", "ref"})
    for (const Field& f : fields.cell)
      if (!tag_field && f.integer && f.components == 1 && iequals(f.name, pref)) tag_field = &f;
  for (const Field& f : fields.cell)
    if (!tag_field && f.integer && f.components == 1) tag_field = &f;
  if (tag_field && !raw.tris.empty()) {
    raw.tris_tagged = true;
    raw.tri_tags.reserve(raw.tris.size());
    for (int64_t id : raw.tri_ids) {
      double v = tag_field->values[static_cast<size_t>(id)];
      raw.tri_tags.push_back(v >= INT32_MIN && v <= INT32_MAX ? static_cast<int>(v) : 0);
    }
  }
  // Quads: the same array (surface_tag is funsheet's 0-based model surface id; the other
  // conventions number from 1); hexes' blocks: "block_id" (0-based).
  raw.quad_name = cell_type_name(9);
  if (tag_field && !raw.quads.empty()) {
    raw.quad_tag_base = iequals(tag_field->name, "surface_tag") ? 0 : 1;
    for (int64_t c : quad_cells) {
      double v = tag_field->values[static_cast<size_t>(c)];
      raw.quad_tags.push_back(v >= INT32_MIN && v <= INT32_MAX ? static_cast<int64_t>(v) : -1);
    }
  }
  for (const Field& f : fields.cell)
    if (f.integer && f.components == 1 && iequals(f.name, "block_id") && raw.hex_tags.empty()) {
      raw.hex_tag_base = 0;
      for (int64_t id : raw.hex_ids) raw.hex_tags.push_back(static_cast<int64_t>(f.values[static_cast<size_t>(id)]));
    }
  // The values on other cells (the boundary quads funsheet writes after the hexes, skipped
  // cells) are dropped.
  if (raw.tets.empty() && !raw.hexes.empty() && static_cast<int64_t>(raw.hexes.size()) != cells.count())
    for (Field& f : fields.cell) {
      std::vector<double> v;
      v.reserve(raw.hexes.size() * static_cast<size_t>(f.components));
      for (int64_t id : raw.hex_ids)
        for (int c = 0; c < f.components; ++c) v.push_back(f.values[static_cast<size_t>(id) * f.components + c]);
      f.values = std::move(v);
    }
}

}  // namespace

RawMesh parse_vtk(const Text& text, Fields* fields_out) {
  Scanner sc(text);
  RawMesh raw;
  raw.node_base = 0;
  raw.cell_word = "cell";
  const bool binary = read_header(text, sc, raw);
  bool have_points = false, have_cells = false, have_types = false;
  CellList cells;
  Fields fields;
  for (;;) {
    std::string_view kw = sc.token();
    if (kw.empty()) break;
    if (iequals(kw, "POINTS")) {
      if (have_points) sc.fail("second POINTS section");
      read_points(sc, binary, raw);
      have_points = true;
    } else if (iequals(kw, "CELLS")) {
      if (have_cells) sc.fail("second CELLS section");
      read_cells(sc, binary, cells);
      have_cells = true;
    } else if (iequals(kw, "CELL_TYPES")) {
      if (!have_cells) sc.fail("CELL_TYPES before CELLS");
      if (have_types) sc.fail("second CELL_TYPES section");
      read_cell_types(sc, binary, cells);
      have_types = true;
    } else if (iequals(kw, "CELL_DATA") || iequals(kw, "POINT_DATA")) {
      bool on_cells = iequals(kw, "CELL_DATA");
      int64_t n = positive_count(sc, "number of data values");
      int64_t expected = on_cells ? cells.count() : static_cast<int64_t>(raw.nodes.size());
      if (n != expected)
        sc.fail(std::string(kw) + " " + std::to_string(n) + " differs from the " + std::to_string(expected) +
                (on_cells ? " cells" : " points") + " (wrong count)");
      sc.skip_line();
      read_attributes(sc, binary, n, on_cells ? fields.cell : fields.point);
    } else if (iequals(kw, "FIELD")) {
      // Dataset-level field data (e.g. TIME, CYCLE) before POINTS: read and dropped.
      std::vector<Field> dropped;
      sc.set_pos(kw.data());
      read_attributes(sc, binary, -1, dropped);
    } else if (iequals(kw, "METADATA")) {
      skip_metadata(sc);
    } else {
      sc.fail("unexpected keyword " + quoted(kw) + (sc.remaining() == 0 ? " at the end of the file: truncated file" : ""));
    }
  }
  if (!have_points) text.fail("no POINTS section (truncated file?)");
  if (!have_cells) text.fail("no CELLS section (truncated file?)");
  if (!have_types) text.fail("no CELL_TYPES section (truncated file?)");
  const std::vector<int64_t> quad_cells = classify_cells(text, cells, raw);
  attach_cell_fields(cells, quad_cells, fields, raw);
  if (fields_out) *fields_out = std::move(fields);
  return raw;
}

// ---------------------------------------------------------------------------------------
// Writer

namespace {

template <class T>
void put_be(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  if constexpr (std::endian::native == std::endian::little) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

std::string vtk_name(const std::string& n) {
  std::string s = n.empty() ? "unnamed" : n;
  for (char& c : s)
    if (is_space(c)) c = '_';
  return s;
}

class Out {
 public:
  Out(std::ostream& os, bool binary) : os_(os), binary_(binary) {}
  ~Out() = default;
  void text(const std::string& s) { buf_ += s; flush_if_big(); }
  void int_value(int64_t v, bool last_in_line) {
    if (binary_) put_be<int32_t>(buf_, static_cast<int32_t>(v));
    else { append_int(buf_, v); buf_ += last_in_line ? '\n' : ' '; }
    flush_if_big();
  }
  void real_value(double v, bool last_in_line) {
    if (binary_) put_be<double>(buf_, v);
    else { append_real(buf_, v); buf_ += last_in_line ? '\n' : ' '; }
    flush_if_big();
  }
  void end_block() { if (binary_) buf_ += '\n'; }
  void finish() { os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size())); buf_.clear(); }

 private:
  void flush_if_big() { if (buf_.size() > (1u << 20)) finish(); }
  std::ostream& os_;
  bool binary_;
  std::string buf_;
};

void write_field(Out& out, const Field& f, size_t count, size_t written_count, bool binary) {
  // One value per entity for `count` entities, padded to `written_count` entities with -1
  // (the tet writer's triangles). VTK's ASCII reader cannot read nan or inf (checked with
  // VTK 9.1): a non-finite value is refused in ASCII, binary stores it.
  if (!binary)
    for (size_t i = 0; i < f.values.size(); ++i)
      if (!std::isfinite(f.values[i]))
        throw Error("field '" + f.name + "': value " + std::to_string(i) +
                    " is not finite, which VTK's ASCII reader cannot read: write binary VTK");
  const int comps = f.components;
  out.text("SCALARS " + vtk_name(f.name) + (f.integer ? " int " : " double ") + std::to_string(comps) +
           "\nLOOKUP_TABLE default\n");
  for (size_t e = 0; e < written_count; ++e)
    for (int c = 0; c < comps; ++c) {
      bool last = c + 1 == comps;
      double v = e < count ? f.values[e * comps + c] : -1.0;
      if (f.integer) out.int_value(static_cast<int64_t>(std::llround(v)), last);
      else out.real_value(v, last);
    }
  out.end_block();
}

void check_fields(const std::vector<Field>& fs, size_t count, const char* what) {
  for (const Field& f : fs) {
    if (f.components < 1 || f.components > 4)
      throw Error("field '" + f.name + "': " + std::to_string(f.components) + " components (1 to 4 can be written to VTK)");
    if (f.values.size() != count * static_cast<size_t>(f.components))
      throw Error("field '" + f.name + "': " + std::to_string(f.values.size()) + " values for " +
                  std::to_string(count) + " " + what + " with " + std::to_string(f.components) + " components");
  }
}

}  // namespace

void write_vtk(std::ostream& os, const HexMesh* hex, const TetMesh* tet, const Fields& fields, bool binary,
               const MeshTags* tags) {
  const std::vector<Vec3>& nodes = hex ? hex->nodes : tet->nodes;
  const size_t ncells_main = hex ? hex->hexes.size() : tet->tets.size();
  const size_t ntris = tet ? tet->tagged_triangles.size() : 0;
  // Tags (docs/formats.md): the boundary quads as VTK_QUAD cells after the hexes, with the
  // cell arrays block_id (hexes) and surface_tag (quads), -1 on the other kind.
  if (tags && !hex) tags = nullptr;
  const size_t nquads = tags ? tags->quads.size() : 0;
  const size_t ncells = ncells_main + ntris + nquads;
  check_fields(fields.cell, ncells_main, hex ? "hexes" : "tets");
  check_fields(fields.point, nodes.size(), "nodes");
  Out out(os, binary);
  out.text(std::string("# vtk DataFile Version 4.2\nfunsheet ") + (hex ? "hex" : "tet") + " mesh\n" +
           (binary ? "BINARY\n" : "ASCII\n") + "DATASET UNSTRUCTURED_GRID\n");
  out.text("POINTS " + std::to_string(nodes.size()) + " double\n");
  for (const Vec3& p : nodes) {
    out.real_value(p.x, false);
    out.real_value(p.y, false);
    out.real_value(p.z, true);
  }
  out.end_block();
  const size_t k = hex ? 8 : 4;
  out.text("CELLS " + std::to_string(ncells) + " " +
           std::to_string(ncells_main * (k + 1) + ntris * 4 + nquads * 5) + "\n");
  for (size_t c = 0; c < ncells_main; ++c) {
    out.int_value(static_cast<int64_t>(k), false);
    for (size_t a = 0; a < k; ++a) out.int_value(hex ? hex->hexes[c][a] : tet->tets[c][a], a + 1 == k);
  }
  for (size_t t = 0; t < ntris; ++t) {
    out.int_value(3, false);
    for (int a = 0; a < 3; ++a) out.int_value(tet->tagged_triangles[t][a], a == 2);
  }
  for (size_t q = 0; q < nquads; ++q) {
    out.int_value(4, false);
    for (int a = 0; a < 4; ++a) out.int_value(tags->quads[q].nodes[a], a == 3);
  }
  out.end_block();
  out.text("CELL_TYPES " + std::to_string(ncells) + "\n");
  for (size_t c = 0; c < ncells; ++c) out.int_value(c < ncells_main ? (hex ? 12 : 10) : tet ? 5 : 9, true);
  out.end_block();
  if (!fields.cell.empty() || ntris || tags) {
    out.text("CELL_DATA " + std::to_string(ncells) + "\n");
    if (ntris) {
      if (tet->triangle_tags.size() != ntris)
        throw Error("tet mesh: " + std::to_string(tet->triangle_tags.size()) + " triangle tags for " +
                    std::to_string(ntris) + " tagged triangles");
      out.text("SCALARS surface_tag int 1\nLOOKUP_TABLE default\n");
      for (size_t c = 0; c < ncells; ++c) out.int_value(c < ncells_main ? -1 : tet->triangle_tags[c - ncells_main], true);
      out.end_block();
    }
    if (tags) {
      out.text("SCALARS block_id int 1\nLOOKUP_TABLE default\n");
      for (size_t c = 0; c < ncells; ++c)
        out.int_value(c >= ncells_main ? -1 : tags->block.empty() ? 0 : tags->block[c], true);
      out.end_block();
      out.text("SCALARS surface_tag int 1\nLOOKUP_TABLE default\n");
      for (size_t c = 0; c < ncells; ++c) out.int_value(c < ncells_main ? -1 : tags->quads[c - ncells_main].surface, true);
      out.end_block();
    }
    for (const Field& f : fields.cell) write_field(out, f, ncells_main, ncells, binary);
  }
  if (!fields.point.empty()) {
    out.text("POINT_DATA " + std::to_string(nodes.size()) + "\n");
    for (const Field& f : fields.point) write_field(out, f, nodes.size(), nodes.size(), binary);
  }
  out.finish();
}

}  // namespace funsheet::io::detail
