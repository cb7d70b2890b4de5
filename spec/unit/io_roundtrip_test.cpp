// Round trips: write -> read gives back exactly the same mesh, for every format the writers
// produce (VTK ASCII and binary, MSH 4.1 and 2.2, Medit), hex and tet meshes, and VTK fields.
// Coordinates are written in shortest round-trip form (std::to_chars) or as big-endian
// doubles, so equality is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "io/mesh_io.hpp"
#include "mesh/grid.hpp"
#include "unit/io_test_util.hpp"

using namespace funsheet;
using funsheet::test::TempDir;

namespace {

/// A 2x3x4 grid with coordinates that have no short decimal form.
HexMesh wobbly_grid() {
  HexMesh m = box_grid(2, 3, 4, {1.0, 1.0 / 3.0, 0.7});
  for (Index i = 0; i < m.num_nodes(); ++i)
    m.nodes[i] += Vec3{0.01 * std::sin(i), 1e-7 * std::cos(3.0 * i), -1e5 * std::sin(0.5 * i) * 1e-9};
  return m;
}

/// The unit cube in 6 Kuhn tets around the diagonal 0-6 (cube nodes in VTK hex order), and
/// its 12 boundary triangles tagged by cube face 1..6 (each face split along the diagonal
/// from its Kuhn path).
TetMesh kuhn_cube() {
  TetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.tets = {{0, 1, 2, 6}, {0, 1, 5, 6}, {0, 3, 2, 6}, {0, 3, 7, 6}, {0, 4, 5, 6}, {0, 4, 7, 6}};
  m.tagged_triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {3, 2, 6}, {3, 6, 7}, {0, 3, 7}, {0, 7, 4}, {1, 2, 6}, {1, 6, 5}};
  m.triangle_tags = {1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6};
  return m;
}

struct Case {
  const char* file;
  io::WriteOptions opt;
};
const Case kCases[] = {{"m.vtk", {false, 41}}, {"m.vtk", {true, 41}}, {"m.msh", {false, 41}},
                       {"m.msh", {false, 22}}, {"m.mesh", {false, 41}}};

std::string describe(const Case& c) {
  return std::string(c.file) + (c.opt.binary ? " binary" : "") + (c.opt.msh_version == 22 ? " msh2.2" : "");
}

std::vector<std::tuple<std::array<Index, 3>, int>> tagged(const TetMesh& m) {
  std::vector<std::tuple<std::array<Index, 3>, int>> v;
  for (size_t i = 0; i < m.tagged_triangles.size(); ++i) v.push_back({m.tagged_triangles[i], m.triangle_tags[i]});
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST(IoRoundTrip, HexMeshEveryFormat) {
  TempDir dir;
  const HexMesh m = wobbly_grid();
  for (const Case& c : kCases) {
    SCOPED_TRACE(describe(c));
    std::string path = dir.file(c.file);
    io::write_hex_mesh(path, m, {}, c.opt);
    io::Warnings w;
    HexMesh r = io::read_hex_mesh(path, &w);
    EXPECT_TRUE(w.empty()) << w.front();
    ASSERT_EQ(r.nodes.size(), m.nodes.size());
    for (size_t i = 0; i < m.nodes.size(); ++i) EXPECT_EQ(r.nodes[i], m.nodes[i]) << "node " << i;
    EXPECT_EQ(r.hexes, m.hexes);
  }
}

TEST(IoRoundTrip, TetMeshWithSurfaceTagsEveryFormat) {
  TempDir dir;
  const TetMesh m = kuhn_cube();
  for (const Case& c : kCases) {
    SCOPED_TRACE(describe(c));
    std::string path = dir.file(c.file);
    io::write_tet_mesh(path, m, {}, c.opt);
    io::Warnings w;
    TetMesh r = io::read_tet_mesh(path, &w);
    EXPECT_TRUE(w.empty()) << w.front();
    EXPECT_EQ(r.nodes, m.nodes);
    EXPECT_EQ(r.tets, m.tets);
    // MSH groups triangles by surface entity, so compare (triangle, tag) pairs as sets.
    EXPECT_EQ(tagged(r), tagged(m));
  }
}

TEST(IoRoundTrip, VtkFieldsAsciiAndBinary) {
  TempDir dir;
  const HexMesh m = wobbly_grid();
  io::Fields f;
  io::Field sheet{"sheet id", {}, 1, true};  // the space must become '_' (VTK names are tokens)
  io::Field quality{"quality", {}, 1, false};
  io::Field assoc{"association", {}, 2, true};
  for (Index h = 0; h < m.num_hexes(); ++h) {
    sheet.values.push_back(h % 5);
    quality.values.push_back(1.0 / (h + 3));
  }
  for (Index n = 0; n < m.num_nodes(); ++n) {
    assoc.values.push_back(n % 3);
    assoc.values.push_back(-n);
  }
  f.cell = {sheet, quality};
  f.point = {assoc};
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    std::string path = dir.file("f.vtk");
    io::write_hex_mesh(path, m, f, {binary, 41});
    io::Fields r;
    io::read_hex_mesh(path, nullptr, &r);
    ASSERT_EQ(r.cell.size(), 2u);
    ASSERT_EQ(r.point.size(), 1u);
    EXPECT_EQ(r.cell[0].name, "sheet_id");
    EXPECT_TRUE(r.cell[0].integer);
    EXPECT_EQ(r.cell[0].values, sheet.values);
    EXPECT_EQ(r.cell[1].name, "quality");
    EXPECT_FALSE(r.cell[1].integer);
    EXPECT_EQ(r.cell[1].values, quality.values);
    EXPECT_EQ(r.point[0].components, 2);
    EXPECT_EQ(r.point[0].values, assoc.values);
  }
}

TEST(IoRoundTrip, FieldOfWrongSizeIsRefusedAndNothingWritten) {
  TempDir dir;
  const HexMesh m = box_grid(1, 1, 2);
  io::Fields f;
  f.cell = {{"sheet", {0.0}, 1, true}};  // 1 value for 2 hexes
  std::string path = dir.file("x.vtk");
  std::string msg = test::error_of([&] { io::write_hex_mesh(path, m, f); });
  EXPECT_NE(msg.find("sheet"), std::string::npos) << msg;
  EXPECT_TRUE(dir.entries().empty()) << dir.entries().front();
}

TEST(IoAtomicWrite, FailureLeavesNoFileAndKeepsTheOldOne) {
  TempDir dir;
  std::string path = dir.write("old.vtk", "previous content");
  EXPECT_THROW(io::atomic_write(path, [](std::ostream& os) {
                 os << "partial";
                 throw Error("boom");
               }),
               Error);
  EXPECT_EQ(test::read_file(path), "previous content");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"old.vtk"});
  io::atomic_write(path, [](std::ostream& os) { os << "new"; });
  EXPECT_EQ(test::read_file(path), "new");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"old.vtk"});
}

TEST(IoAtomicWrite, MissingFolderIsAnErrorNamingThePath) {
  std::string path = "/nonexistent-funsheet-dir/out.vtk";
  std::string msg = test::error_of([&] { io::write_hex_mesh(path, box_grid(1, 1, 1)); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(IoRoundTrip, ParseFromMemoryMatchesTheFileReader) {
  TempDir dir;
  const HexMesh m = wobbly_grid();
  std::string path = dir.file("m.msh");
  io::write_hex_mesh(path, m);
  HexMesh r = io::parse_hex_mesh(test::read_file(path), io::Format::Msh, "buffer");
  EXPECT_EQ(r.nodes, m.nodes);
  EXPECT_EQ(r.hexes, m.hexes);
}

TEST(IoWrite, NonFiniteFieldValueIsRefusedInAsciiVtkOnly) {
  TempDir dir;
  const HexMesh m = box_grid(1, 1, 2);
  io::Fields f;
  f.cell = {{"quality", {0.5, std::nan("")}, 1, false}};
  std::string path = dir.file("a.vtk");
  std::string msg = test::error_of([&] { io::write_hex_mesh(path, m, f); });
  EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
  EXPECT_TRUE(dir.entries().empty());
  io::write_hex_mesh(path, m, f, {true, 41});
  io::Fields r;
  io::read_hex_mesh(path, nullptr, &r);
  ASSERT_EQ(r.cell.size(), 1u);
  EXPECT_EQ(r.cell[0].values[0], 0.5);
  EXPECT_TRUE(std::isnan(r.cell[0].values[1]));
}

TEST(IoWrite, InvalidMeshIsRefusedBeforeAnyFileIsCreated) {
  TempDir dir;
  HexMesh m = box_grid(1, 1, 1);
  m.hexes[0][3] = 8;  // one past the last node
  std::string msg = test::error_of([&] { io::write_hex_mesh(dir.file("a.msh"), m); });
  EXPECT_NE(msg.find("hex 0 has node 8 out of range"), std::string::npos) << msg;
  m = box_grid(1, 1, 1);
  m.nodes[2].y = INFINITY;
  msg = test::error_of([&] { io::write_hex_mesh(dir.file("a.mesh"), m); });
  EXPECT_NE(msg.find("node 2 has a non-finite coordinate"), std::string::npos) << msg;
  EXPECT_TRUE(dir.entries().empty());
}
