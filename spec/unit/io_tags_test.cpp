// Tags in mesh files (io/tags.hpp, docs/formats.md): the boundary quads by model surface and
// each hex's block, written in every format (VTK, MSH 4.1 and 2.2, Medit, Exodus II) and read
// back the same; mirrored hexes renumbered on reading, tangled meshes left alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "io/mesh_io.hpp"
#include "io/tags.hpp"
#include "mesh/grid.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "unit/io_test_util.hpp"

using namespace funsheet;
using funsheet::test::TempDir;

namespace {

/// A 2x2x3 grid whose boundary faces carry the label of the box side they lie on (0..5, by
/// the outward normal's axis and sign), blocks by layer in z.
struct Tagged {
  HexMesh mesh;
  FaceLabels labels;
  std::vector<int> block;
};
Tagged tagged_grid() {
  Tagged t;
  t.mesh = box_grid(2, 2, 3, {1, 1, 1.5});
  Topology topo = build_topology(t.mesh);
  t.labels = no_labels(t.mesh);
  for (Index h = 0; h < t.mesh.num_hexes(); ++h) {
    for (int k = 0; k < 6; ++k)
      if (topo.is_boundary_face[topo.hex_faces[h][k]]) t.labels[h][k] = k;  // grid: local face k faces side k
    Vec3 c{};
    for (Index v : t.mesh.hexes[h]) c += t.mesh.nodes[v] / 8.0;
    t.block.push_back(static_cast<int>(c.z / 0.5));
  }
  return t;
}

/// (sorted nodes, surface) of every quad: independent of order and rotation.
std::multiset<std::pair<std::array<Index, 4>, int>> quad_set(const io::MeshTags& t) {
  std::multiset<std::pair<std::array<Index, 4>, int>> s;
  for (const io::BoundaryQuad& q : t.quads) {
    auto k = q.nodes;
    std::sort(k.begin(), k.end());
    s.insert({k, q.surface});
  }
  return s;
}

struct Case {
  const char* file;
  io::WriteOptions opt;
};
const Case kCases[] = {{"m.vtk", {false, 41}}, {"m.vtk", {true, 41}}, {"m.msh", {false, 41}},
                       {"m.msh", {false, 22}}, {"m.mesh", {false, 41}}, {"m.exo", {false, 41}}};

}  // namespace

TEST(IoTags, BoundaryQuadsAreTheLabelledBoundaryFacesOutward) {
  Tagged g = tagged_grid();
  io::MeshTags t = io::boundary_tags(g.mesh, g.labels, g.block);
  // 2x2 faces on each of x/y sides... : 2*(2*3) + 2*(2*3) + 2*(2*2) = 32 boundary quads.
  EXPECT_EQ(t.quads.size(), 32u);
  std::map<int, int> per_surface;
  for (const io::BoundaryQuad& q : t.quads) {
    ++per_surface[q.surface];
    // Outward: the normal (right-hand rule) points away from the hex's centre.
    Vec3 c{};
    for (Index v : g.mesh.hexes[q.hex]) c += g.mesh.nodes[v] / 8.0;
    const Vec3& a = g.mesh.nodes[q.nodes[0]];
    Vec3 n = cross(g.mesh.nodes[q.nodes[1]] - a, g.mesh.nodes[q.nodes[3]] - a);
    EXPECT_GT(dot(n, a - c), 0) << "quad of hex " << q.hex << " face " << q.face;
  }
  EXPECT_EQ(per_surface, (std::map<int, int>{{0, 6}, {1, 6}, {2, 6}, {3, 6}, {4, 4}, {5, 4}}));
  // A cut label (>= kCutLabelBase) on a boundary face is no model surface: not written.
  g.labels[0][0] = kCutLabelBase;
  EXPECT_EQ(io::boundary_tags(g.mesh, g.labels, g.block).quads.size(), 31u);
}

TEST(IoTags, EveryFormatWritesAndReadsBackTheSameTags) {
  TempDir dir;
  Tagged g = tagged_grid();
  const io::MeshTags t = io::boundary_tags(g.mesh, g.labels, g.block);
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::string(c.file) + (c.opt.binary ? " binary" : "") + (c.opt.msh_version == 22 ? " 2.2" : ""));
    const std::string path = dir.file(c.file);
    io::write_hex_mesh(path, g.mesh, {}, c.opt, t);
    io::Warnings w;
    io::MeshTags r;
    HexMesh m = io::read_hex_mesh(path, &w, nullptr, &r);
    EXPECT_TRUE(w.empty()) << w.front();
    EXPECT_EQ(m.nodes, g.mesh.nodes);
    EXPECT_EQ(m.hexes, g.mesh.hexes);
    EXPECT_EQ(r.block, g.block);
    EXPECT_EQ(quad_set(r), quad_set(t));
    EXPECT_EQ(io::labels_from_tags(m, r), g.labels);
    // Without asking for tags the quads are skipped cells, as they always were.
    io::Warnings w2;
    io::read_hex_mesh(path, &w2);
    if (std::string(c.file) != "m.exo") {
      ASSERT_EQ(w2.size(), 1u);
      EXPECT_NE(w2[0].find("skipped"), std::string::npos) << w2[0];
    }
  }
}

TEST(IoTags, MshHasOnePhysicalSurfacePerModelSurfaceAndOneVolumePerBlock) {
  TempDir dir;
  Tagged g = tagged_grid();
  const std::string path = dir.file("m.msh");
  io::write_hex_mesh(path, g.mesh, {}, {}, io::boundary_tags(g.mesh, g.labels, g.block));
  const std::string text = test::read_file(path);
  for (int s = 0; s < 6; ++s)
    EXPECT_NE(text.find("2 " + std::to_string(s + 1) + " \"surface_" + std::to_string(s) + "\""), std::string::npos) << s;
  for (int b = 0; b < 3; ++b)
    EXPECT_NE(text.find("3 " + std::to_string(b + 1) + " \"block_" + std::to_string(b) + "\""), std::string::npos) << b;
}

TEST(IoTags, ExodusRefusesWhatItCannotWriteOrRead) {
  TempDir dir;
  Tagged g = tagged_grid();
  io::MeshTags t = io::boundary_tags(g.mesh, g.labels, g.block);
  t.block.pop_back();
  std::string msg = test::error_of([&] { io::write_hex_mesh(dir.file("m.exo"), g.mesh, {}, {}, t); });
  EXPECT_NE(msg.find("block ids"), std::string::npos) << msg;
  EXPECT_TRUE(dir.entries().empty());
  test::expect_hex_read_error(dir.write("x.exo", "not netcdf at all\n"), "not a readable Exodus II file");
  test::expect_hex_read_error(dir.write("e.exo", ""), "empty file");
}

TEST(IoTags, QuadsThatAreNotBoundaryFacesAreLeftOutWithAWarning) {
  TempDir dir;
  Tagged g = tagged_grid();
  // Medit: one quad on an interior face (HexaLab's files list some), ref 3.
  std::string text = "MeshVersionFormatted 2\nDimension 3\nVertices\n" + std::to_string(g.mesh.nodes.size()) + "\n";
  for (const Vec3& p : g.mesh.nodes)
    text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " 0\n";
  const Hex& h0 = g.mesh.hexes[0];
  text += "Quadrilaterals\n2\n";
  for (int k : {1, 4}) {  // face 1 (x = 1) of hex 0 is interior, face 4 (z = 0) boundary
    for (int a = 0; a < 4; ++a) text += std::to_string(h0[ref::kFaces[k][a]] + 1) + " ";
    text += "3\n";
  }
  text += "Hexahedra\n" + std::to_string(g.mesh.hexes.size()) + "\n";
  for (const Hex& h : g.mesh.hexes) {
    for (Index v : h) text += std::to_string(v + 1) + " ";
    text += "0\n";
  }
  text += "End\n";
  io::Warnings w;
  io::MeshTags r;
  io::read_hex_mesh(dir.write("q.mesh", text), &w, nullptr, &r);
  ASSERT_EQ(r.quads.size(), 1u);
  EXPECT_EQ(r.quads[0].hex, 0);
  EXPECT_EQ(r.quads[0].face, 4);
  EXPECT_EQ(r.quads[0].surface, 2);
  EXPECT_TRUE(r.block.empty());  // refs 0: no blocks
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("1 of 2 tagged quads are not boundary faces"), std::string::npos) << w[0];
}

// ---- Mirrored node order (gmds' notch_blocks.vtk numbers 4 of its 7 hexes so) ----

namespace {
std::string vtk_of(const HexMesh& m) {
  std::string s = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " +
                  std::to_string(m.nodes.size()) + " double\n";
  for (const Vec3& p : m.nodes) s += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  s += "CELLS " + std::to_string(m.hexes.size()) + " " + std::to_string(9 * m.hexes.size()) + "\n";
  for (const Hex& h : m.hexes) {
    s += "8";
    for (Index v : h) s += " " + std::to_string(v);
    s += "\n";
  }
  s += "CELL_TYPES " + std::to_string(m.hexes.size()) + "\n";
  for (size_t i = 0; i < m.hexes.size(); ++i) s += "12\n";
  return s;
}
Hex mirrored(const Hex& a) { return {a[4], a[5], a[6], a[7], a[0], a[1], a[2], a[3]}; }
}  // namespace

TEST(IoMirrored, MirroredHexesAreRenumberedWithOneWarning) {
  TempDir dir;
  const HexMesh grid = box_grid(3, 2, 1);
  HexMesh m = grid;
  for (Index h : {0, 3, 4}) m.hexes[h] = mirrored(m.hexes[h]);
  {  // as written, the orientation check refuses it
    Topology t = build_topology(m);
    bool conflict = false;
    for (const Diagnostic& d : validate(m, t, 1)) conflict = conflict || d.problem == Problem::InconsistentOrientation;
    EXPECT_TRUE(conflict);
  }
  io::Warnings w;
  HexMesh r = io::read_hex_mesh(dir.write("m.vtk", vtk_of(m)), &w);
  EXPECT_EQ(r.hexes, grid.hexes);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("3 of 6 hexes are numbered mirrored"), std::string::npos) << w[0];
  Topology t = build_topology(r);
  EXPECT_TRUE(validate(r, t, 1).empty());
}

TEST(IoMirrored, AFoldedMeshIsLeftAsItIs) {
  // Two hexes along x; the far side of the second is moved back inside the first: it is
  // folded over its neighbour, every corner Jacobian negative, but numbered consistently.
  // Renumbering it would make the two traverse their shared face the same way: tangled, so
  // the reader leaves it (and `check` reports the inversion, as before).
  TempDir dir;
  HexMesh m = box_grid(2, 1, 1, {2, 1, 1});
  for (Vec3& p : m.nodes)
    if (p.x > 1.5) p.x = 0.5;
  for (int c = 0; c < 8; ++c) ASSERT_LT(corner_jacobian(m, 1, c), 0) << c;
  io::Warnings w;
  HexMesh r = io::read_hex_mesh(dir.write("t.vtk", vtk_of(m)), &w);
  EXPECT_EQ(r.hexes, m.hexes);
  EXPECT_TRUE(w.empty()) << w.front();
}

TEST(IoMirrored, AWhollyMirroredMeshIsRenumberedEverywhere) {
  TempDir dir;
  const HexMesh grid = box_grid(2, 2, 2);
  HexMesh m = grid;
  for (Hex& h : m.hexes) h = mirrored(h);  // consistent, but every hex left-handed
  io::Warnings w;
  EXPECT_EQ(io::read_hex_mesh(dir.write("a.vtk", vtk_of(m)), &w).hexes, grid.hexes);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("8 of 8 hexes"), std::string::npos) << w[0];
}
