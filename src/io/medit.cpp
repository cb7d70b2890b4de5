// Medit .mesh ASCII (INRIA, as written by HexaLab, ultimaille, cinolib, MMG, TetGen, gmsh).
// Reference: P. Frey, "MEDIT: an interactive mesh visualization software", INRIA RT-0253,
// and the libMeshb keyword list.
//
// Decisions (tested in spec/unit/io_medit_test.cpp):
// - Keywords are case-insensitive; counts may follow on the same line or the next one
//   ("Dimension 3" and "Dimension\n3"); '#' starts a comment to the end of the line.
// - Vertices: x y z ref; Hexahedra: 8 nodes + ref (VTK node order); Tetrahedra: 4 + ref.
//   Indices are 1-based; a 0, a negative or a too large index is an error.
// - Quadrilaterals, Triangles, Edges, Corners, Ridges, Required*, Normals, Tangents and the
//   other known blocks are skipped by their exact record size. HexaLab's Quadrilaterals
//   blocks that also list interior faces (Gear.mesh, Lego_L0.mesh) are harmless: the
//   boundary is derived from the hexes, so any quads are only reported as skipped; a caller
//   asking for tags (io/tags.hpp) gets the quads on boundary faces with ref >= 1 (surface =
//   ref - 1), the others are left out with a warning.
// - A tet read keeps Triangles as tagged surface triangles, the tag being the ref.
// - Unknown keywords followed by a count: skipped line by line with a warning. A missing
//   End is accepted with a warning (the counts all matched, but the file may be cut).
// - Dimension 2 and binary .meshb (MeshVersionUnformatted) are rejected.
#include <ostream>

#include "io/raw_mesh.hpp"

namespace funsheet::io::detail {
namespace {

/// Known blocks and their record sizes (numbers per record) for dimension 3.
struct Block {
  const char* name;
  int size;
};
constexpr Block kSkipped[] = {
    {"Edges", 3}, {"Triangles", 4}, {"Quadrilaterals", 5}, {"Prisms", 7}, {"Pyramids", 6},
    {"Corners", 1}, {"Ridges", 1}, {"RequiredVertices", 1}, {"RequiredEdges", 1},
    {"RequiredTriangles", 1}, {"RequiredQuadrilaterals", 1}, {"RequiredTetrahedra", 1},
    {"RequiredHexahedra", 1}, {"Normals", 3}, {"Tangents", 3}, {"NormalAtVertices", 2},
    {"NormalAtTriangleVertices", 3}, {"NormalAtQuadrilateralVertices", 3},
    {"TangentAtEdges", 3}, {"TangentAtVertices", 2}, {"EdgesP2", 4}, {"TrianglesP2", 7},
    {"QuadrilateralsQ2", 10}, {"TetrahedraP2", 11}, {"HexahedraQ2", 28},
    {"SubDomainFromMesh", 4}, {"SubDomainFromGeom", 4}, {"VertexOnGeometricVertex", 2},
    {"VertexOnGeometricEdge", 3}, {"EdgeOnGeometricEdge", 2}, {"Crack", 2}, {"Equivalences", 2}};

}  // namespace

RawMesh parse_medit(const Text& text) {
  Scanner sc(text);
  sc.comment = '#';
  RawMesh raw;
  raw.node_base = 1;
  raw.cell_word = "element";
  raw.quad_name = "Quadrilaterals";
  bool have_version = false, have_dim = false, have_vertices = false, have_end = false;
  int64_t hexes_block = 0, tets_block = 0, tris_block = 0;
  for (;;) {
    std::string_view kw = sc.token();
    if (kw.empty()) break;
    if (iequals(kw, "End")) { have_end = true; break; }
    if (iequals(kw, "MeshVersionFormatted")) {
      int64_t v = sc.integer("mesh version");
      if (v < 1 || v > 4) sc.fail("MeshVersionFormatted " + std::to_string(v) + " (1 to 4 expected)");
      have_version = true;
      continue;
    }
    if (iequals(kw, "MeshVersionUnformatted"))
      sc.fail("binary Medit (.meshb) is not supported");
    if (!have_version)
      sc.fail("not a Medit mesh: it must start with MeshVersionFormatted, found " + quoted(kw));
    if (iequals(kw, "Dimension")) {
      int64_t d = sc.integer("dimension");
      if (d != 3) sc.fail("Dimension " + std::to_string(d) + ": only 3D meshes are supported");
      have_dim = true;
      continue;
    }
    if (!have_dim && !iequals(kw, "Identifier") && !iequals(kw, "Geometry"))
      sc.fail("keyword " + quoted(kw) + " before Dimension");
    if (iequals(kw, "Identifier") || iequals(kw, "Geometry")) {  // a string argument
      sc.token();
      continue;
    }
    const char* block_start = kw.data();
    int64_t n = sc.integer((std::string("number of ") + std::string(kw)).c_str());
    const std::string what(kw);
    if (iequals(kw, "Vertices")) {
      if (have_vertices) sc.fail("second Vertices block");
      sc.check_count(n, 8, "vertices");
      raw.nodes.resize(static_cast<size_t>(n));
      for (int64_t i = 0; i < n; ++i) {
        Vec3& p = raw.nodes[static_cast<size_t>(i)];
        p.x = sc.real("x coordinate");
        p.y = sc.real("y coordinate");
        p.z = sc.real("z coordinate");
        check_finite(sc, p, i + 1);
        sc.integer("vertex reference");
      }
      have_vertices = true;
    } else if (iequals(kw, "Hexahedra")) {
      sc.check_count(n, 18, "hexahedra");
      raw.hexes.reserve(raw.hexes.size() + static_cast<size_t>(n));
      for (int64_t e = 0; e < n; ++e) {
        Hex h;
        for (Index& v : h) v = to_index(sc, sc.integer("hexahedron node index"), 1);
        raw.hex_tags.push_back(sc.integer("hexahedron reference"));
        raw.hexes.push_back(h);
        raw.hex_ids.push_back(++hexes_block);
      }
    } else if (iequals(kw, "Tetrahedra")) {
      sc.check_count(n, 10, "tetrahedra");
      raw.tets.reserve(raw.tets.size() + static_cast<size_t>(n));
      for (int64_t e = 0; e < n; ++e) {
        std::array<Index, 4> t;
        for (Index& v : t) v = to_index(sc, sc.integer("tetrahedron node index"), 1);
        sc.integer("tetrahedron reference");
        raw.tets.push_back(t);
        raw.tet_ids.push_back(++tets_block);
      }
    } else if (iequals(kw, "Quadrilaterals")) {
      // Kept as tagged quads (ref = surface + 1; io/tags.hpp) for a caller that asks for
      // tags; skipped otherwise (to_hex_mesh).
      sc.check_count(n, 10, "quadrilaterals");
      for (int64_t e = 0; e < n; ++e) {
        std::array<Index, 4> q;
        for (Index& v : q) v = to_index(sc, sc.integer("quadrilateral node index"), 1);
        raw.quad_tags.push_back(sc.integer("quadrilateral reference"));
        raw.quads.push_back(q);
      }
    } else if (iequals(kw, "Triangles")) {
      sc.check_count(n, 8, "triangles");
      for (int64_t e = 0; e < n; ++e) {
        std::array<Index, 3> t;
        for (Index& v : t) v = to_index(sc, sc.integer("triangle node index"), 1);
        int64_t ref = sc.integer("triangle reference");
        raw.tris.push_back(t);
        raw.tri_ids.push_back(++tris_block);
        raw.tri_tags.push_back(ref >= INT32_MIN && ref <= INT32_MAX ? static_cast<int>(ref) : 0);
      }
      raw.tris_tagged = true;
    } else {
      const Block* known = nullptr;
      for (const Block& b : kSkipped)
        if (iequals(kw, b.name)) known = &b;
      if (known) {
        sc.check_count(n, 2 * known->size, what);
        for (int64_t r = 0; r < n * known->size; ++r) sc.real(what.c_str());
        if (n) raw.skipped[known->name] += n;
      } else {
        // Unknown block: one record per line is the universal Medit layout.
        sc.check_count(n, 2, what);
        sc.skip_line();
        for (int64_t r = 0; r < n; ++r) {
          if (sc.remaining() == 0) sc.fail("file ends inside block " + quoted(what) + ": truncated file or wrong count");
          sc.skip_line();
        }
        raw.notes.push_back("unknown block " + quoted(what) + " (" + std::to_string(n) + " lines, line " +
                            std::to_string(text.line_of(block_start)) + ") skipped");
      }
    }
  }
  if (!have_version) text.fail("not a Medit mesh (no MeshVersionFormatted)");
  if (!have_vertices) text.fail("no Vertices block (truncated file?)");
  if (!have_end) raw.notes.push_back("no End keyword (the file may be truncated)");
  return raw;
}

// ---------------------------------------------------------------------------------------
// Writer: MeshVersionFormatted 2 (double precision), refs 0 on vertices and volume cells,
// a tet mesh's tagged triangles as Triangles with their tag as ref.

void write_medit(std::ostream& os, const HexMesh* hex, const TetMesh* tet, const MeshTags* tags) {
  const std::vector<Vec3>& nodes = hex ? hex->nodes : tet->nodes;
  if (tet && tet->triangle_tags.size() != tet->tagged_triangles.size())
    throw Error("tet mesh: " + std::to_string(tet->triangle_tags.size()) + " triangle tags for " +
                std::to_string(tet->tagged_triangles.size()) + " tagged triangles");
  std::string out = "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" + std::to_string(nodes.size()) + "\n";
  auto flush = [&] {
    if (out.size() > (1u << 20)) { os.write(out.data(), static_cast<std::streamsize>(out.size())); out.clear(); }
  };
  for (const Vec3& p : nodes) {
    append_real(out, p.x); out += ' ';
    append_real(out, p.y); out += ' ';
    append_real(out, p.z); out += " 0\n";
    flush();
  }
  auto cells = [&](const char* name, const auto& list, const std::vector<int>* refs) {
    if (list.empty()) return;
    out += std::string("\n") + name + "\n" + std::to_string(list.size()) + "\n";
    for (size_t c = 0; c < list.size(); ++c) {
      for (Index v : list[c]) { append_int(out, int64_t(v) + 1); out += ' '; }
      append_int(out, refs ? (*refs)[c] : 0);
      out += '\n';
      flush();
    }
  };
  if (hex && tags) {
    // Tags (docs/formats.md): quads with ref = model surface + 1, hexes with ref = block + 1.
    std::vector<std::array<Index, 4>> quads;
    std::vector<int> quad_refs, hex_refs;
    for (const BoundaryQuad& q : tags->quads) {
      quads.push_back(q.nodes);
      quad_refs.push_back(q.surface + 1);
    }
    for (size_t h = 0; h < hex->hexes.size(); ++h) hex_refs.push_back(tags->block.empty() ? 1 : tags->block[h] + 1);
    cells("Quadrilaterals", quads, &quad_refs);
    cells("Hexahedra", hex->hexes, &hex_refs);
  } else if (hex) {
    cells("Hexahedra", hex->hexes, nullptr);
  }
  if (tet) {
    cells("Triangles", tet->tagged_triangles, &tet->triangle_tags);
    cells("Tetrahedra", tet->tets, nullptr);
  }
  out += "\nEnd\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace funsheet::io::detail
