// Bad input, one test per case: each read fails with one line that names the file and the
// problem (funsheet::Error), never a crash, a hang or a huge allocation.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "io/mesh_io.hpp"
#include "mesh/grid.hpp"
#include "unit/io_test_util.hpp"

using namespace funsheet;
using funsheet::test::expect_hex_read_error;
using funsheet::test::TempDir;

namespace {

// Two unit hexes stacked along z, on 12 nodes, in each format (written by hand).
const std::string kVtk = R"(# vtk DataFile Version 3.0
two hexes
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 12 double
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
0 0 2
1 0 2
1 1 2
0 1 2
CELLS 2 18
8 0 1 2 3 4 5 6 7
8 4 5 6 7 8 9 10 11
CELL_TYPES 2
12
12
)";

const std::string kMsh41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 12 1 12
3 1 0 12
1
2
3
4
5
6
7
8
9
10
11
12
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
0 0 2
1 0 2
1 1 2
0 1 2
$EndNodes
$Elements
1 2 1 2
3 1 5 2
1 1 2 3 4 5 6 7 8
2 5 6 7 8 9 10 11 12
$EndElements
)";

const std::string kMsh22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
12
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0 0 1
6 1 0 1
7 1 1 1
8 0 1 1
9 0 0 2
10 1 0 2
11 1 1 2
12 0 1 2
$EndNodes
$Elements
2
1 5 2 0 1 1 2 3 4 5 6 7 8
2 5 2 0 1 5 6 7 8 9 10 11 12
$EndElements
)";

const std::string kMedit = R"(MeshVersionFormatted 1
Dimension 3
Vertices
12
0 0 0 0
1 0 0 0
1 1 0 0
0 1 0 0
0 0 1 0
1 0 1 0
1 1 1 0
0 1 1 0
0 0 2 0
1 0 2 0
1 1 2 0
0 1 2 0
Hexahedra
2
1 2 3 4 5 6 7 8 0
5 6 7 8 9 10 11 12 0
End
)";

/// `text` with the first occurrence of `from` replaced by `to` (the test fails if absent).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  size_t p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}
std::string cut_before(const std::string& text, const std::string& at) {
  size_t p = text.find(at);
  EXPECT_NE(p, std::string::npos) << at;
  return text.substr(0, p);
}

}  // namespace

TEST(IoBadInput, TheHandWrittenFilesAreValid) {
  TempDir d;
  for (auto [name, text] : {std::pair{"a.vtk", kVtk}, {"a.msh", kMsh41}, {"b.msh", kMsh22}, {"a.mesh", kMedit}}) {
    HexMesh m = io::read_hex_mesh(d.write(name, text));
    EXPECT_EQ(m.num_hexes(), 2) << name;
    EXPECT_EQ(m.num_nodes(), 12) << name;
    EXPECT_EQ(m.hexes[1], (Hex{4, 5, 6, 7, 8, 9, 10, 11})) << name;
  }
}

TEST(IoBadInput, MissingFile) {
  expect_hex_read_error("/nonexistent-funsheet/none.vtk", "No such file");
}

TEST(IoBadInput, UnknownExtension) {
  TempDir d;
  expect_hex_read_error(d.write("a.stl", kVtk), "unknown extension '.stl'");
}

TEST(IoBadInput, NoExtension) {
  TempDir d;
  expect_hex_read_error(d.write("mesh", kVtk), "no file extension");
}

TEST(IoBadInput, Directory) {
  TempDir d;
  std::filesystem::create_directory(d.file("dir.vtk"));
  expect_hex_read_error(d.file("dir.vtk"), "is a directory");
}

TEST(IoBadInput, EmptyFile) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", ""), "empty file");
}

TEST(IoBadInput, NotAVtkFile) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", "solid cube\nfacet normal 0 0 1\n"), "not a VTK legacy file");
}

TEST(IoBadInput, UnsupportedVtkDataset) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "UNSTRUCTURED_GRID", "POLYDATA")), "'POLYDATA' is not supported");
}

TEST(IoBadInput, TruncatedVtk) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", cut_before(kVtk, "9 10 11")), "truncated");
}

TEST(IoBadInput, TruncatedBinaryVtk) {
  TempDir d;
  std::string path = d.file("b.vtk");
  io::write_hex_mesh(path, box_grid(2, 2, 2), {}, {true, 41});
  std::string bytes = test::read_file(path);
  // Cut in the middle of the binary point coordinates, and at the last byte.
  expect_hex_read_error(d.write("b.vtk", bytes.substr(0, bytes.size() / 4)), "truncated");
  expect_hex_read_error(d.write("c.vtk", bytes.substr(0, bytes.size() - 2)), "truncated");
}

TEST(IoBadInput, BinaryVtkCellsEndBeforeTheirCount) {
  // Found by the fuzzer (CI, fuzz_vtk): CELLS declares 6 cells in 13 integers, and the 13
  // integers end after 3 cells. The reader read the next node count past its buffer.
  TempDir d;
  std::string bytes = "# vtk DataFile Version 4.2\nfuzz\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n";
  auto be32 = [&](uint32_t v) {
    for (int k = 3; k >= 0; --k) bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
  };
  const double xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (double c : xyz) {
    uint64_t u;
    std::memcpy(&u, &c, 8);
    for (int k = 7; k >= 0; --k) bytes.push_back(static_cast<char>((u >> (8 * k)) & 0xff));
  }
  bytes += "\nCELLS 6 13\n";
  for (uint32_t v : {4u, 0u, 1u, 2u, 3u, 3u, 0u, 2u, 1u, 3u, 0u, 1u, 2u}) be32(v);
  bytes += "\n";
  expect_hex_read_error(d.write("cells.vtk", bytes), "the integers end at cell 3");
}

TEST(IoBadInput, TruncatedMsh) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", cut_before(kMsh41, "2 5 6 7 8")), "truncated");
}

TEST(IoBadInput, TruncatedMedit) {
  TempDir d;
  expect_hex_read_error(d.write("a.mesh", cut_before(kMedit, "5 6 7 8 9")), "truncated");
}

TEST(IoBadInput, WrongCountVtkPoints) {
  TempDir d;
  // One point too many declared: the reader meets CELLS where a coordinate was due.
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "POINTS 12", "POINTS 13")), "a count is wrong");
}

TEST(IoBadInput, WrongCountVtkCellsSize) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "CELLS 2 18", "CELLS 2 19")), "does not match");
}

TEST(IoBadInput, WrongCountVtkCellTypes) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "CELL_TYPES 2", "CELL_TYPES 3")), "wrong count");
}

TEST(IoBadInput, WrongCountMshNodes) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh22, "$Nodes\n12", "$Nodes\n11")), "wrong count");
}

TEST(IoBadInput, WrongCountMshElementBlocks) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh41, "1 2 1 2\n3 1 5 2", "1 3 1 3\n3 1 5 2")), "wrong count");
}

TEST(IoBadInput, WrongCountMedit) {
  TempDir d;
  expect_hex_read_error(d.write("a.mesh", edit(kMedit, "Hexahedra\n2", "Hexahedra\n3")), "wrong count");
}

TEST(IoBadInput, NonNumericCoordinate) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "1 1 2\n", "1 abc 2\n")), "found 'abc'");
}

TEST(IoBadInput, NonNumericNodeIndex) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh22, "9 10 11 12", "9 10 x11 12")), "found 'x11'");
}

TEST(IoBadInput, NumberWithTrailingGarbage) {
  TempDir d;
  expect_hex_read_error(d.write("a.mesh", edit(kMedit, "1 1 2 0", "1 1 2.5.1 0")), "found '2.5.1'");
}

TEST(IoBadInput, NodeIndexOutOfRange) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "8 9 10 11", "8 9 10 12")), "node 12 out of range");
}

TEST(IoBadInput, NegativeNodeIndex) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "8 0 1 2", "8 -1 1 2")), "node index -1 out of range");
}

TEST(IoBadInput, ZeroNodeIndexInMedit) {
  TempDir d;
  // Medit numbers nodes from 1.
  expect_hex_read_error(d.write("a.mesh", edit(kMedit, "1 2 3 4 5 6 7 8 0", "0 2 3 4 5 6 7 8 0")), "node index 0 out of range");
}

TEST(IoBadInput, UndefinedMshNodeTag) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh41, "9 10 11 12\n$End", "9 10 11 13\n$End")), "node 13 is not defined");
}

TEST(IoBadInput, HexWithRepeatedNode) {
  TempDir d;
  // Decision: rejected by the reader, naming the cell (Def. 1 needs 8 distinct nodes).
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "8 4 5 6 7 8 9 10 11", "8 4 5 6 7 8 9 10 10")),
                        "cell 1 (hexahedron) lists node 10 twice");
  expect_hex_read_error(d.write("a.msh", edit(kMsh41, "2 5 6 7 8 9 10 11 12", "2 5 6 7 8 9 10 12 12")),
                        "element 2 (hexahedron) lists node 12 twice");
}

TEST(IoBadInput, HexWithWrongNodeCount) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(edit(kVtk, "CELLS 2 18", "CELLS 2 17"), "8 4 5 6 7 8 9 10 11", "7 4 5 6 7 8 9 10")),
                        "VTK_HEXAHEDRON (12) with 7 nodes");
}

TEST(IoBadInput, MixedCellsVtk) {
  TempDir d;
  std::string text = edit(edit(edit(kVtk, "CELLS 2 18", "CELLS 3 23"), "CELL_TYPES 2\n12\n12", "CELL_TYPES 3\n12\n12\n10"),
                          "8 4 5 6 7 8 9 10 11\n", "8 4 5 6 7 8 9 10 11\n4 0 1 2 4\n");
  expect_hex_read_error(d.write("a.vtk", text), "not a hexahedral mesh: besides 2 hexahedra it has tetrahedra: 1");
}

TEST(IoBadInput, MixedCellsMsh) {
  TempDir d;
  std::string text = edit(edit(kMsh22, "$Elements\n2\n", "$Elements\n3\n"), "$EndElements", "3 6 2 0 1 1 2 3 5 6 7\n$EndElements");
  expect_hex_read_error(d.write("a.msh", text), "6-node prisms (6): 1");
}

TEST(IoBadInput, MixedCellsMedit) {
  TempDir d;
  expect_hex_read_error(d.write("a.mesh", edit(kMedit, "End", "Tetrahedra\n1\n1 2 3 5 0\nEnd")), "tetrahedra: 1");
}

TEST(IoBadInput, EmptyMeshNoCells) {
  TempDir d;
  std::string text = cut_before(kVtk, "CELLS") + "CELLS 0 0\nCELL_TYPES 0\n";
  expect_hex_read_error(d.write("a.vtk", text), "empty mesh: no hexahedra");
}

TEST(IoBadInput, EmptyMeshOnlyQuads) {
  TempDir d;
  std::string text = cut_before(kMedit, "Hexahedra") + "Quadrilaterals\n1\n1 2 3 4 0\nEnd\n";
  expect_hex_read_error(d.write("a.mesh", text), "only lower-dimensional cells: Quadrilaterals: 1");
}

TEST(IoBadInput, NanCoordinate) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "1 1 2\n", "1 nan 2\n")), "node 10 has a non-finite coordinate");
}

TEST(IoBadInput, InfiniteCoordinate) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh22, "3 1 1 0\n", "3 1 inf 0\n")), "node 3 has a non-finite coordinate");
  expect_hex_read_error(d.write("a.mesh", edit(kMedit, "1 1 1 0\n", "1 1e999 1 0\n")), "node 7 has a non-finite coordinate");
}

TEST(IoBadInput, AbsurdPointCount) {
  TempDir d;
  // Must fail on the count, before allocating 24 TB.
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "POINTS 12", "POINTS 999999999999")), "exceeds the supported maximum");
  expect_hex_read_error(d.write("b.vtk", edit(kVtk, "POINTS 12", "POINTS 99999999")), "bytes follow");
}

TEST(IoBadInput, AbsurdCellsSize) {
  TempDir d;
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "CELLS 2 18", "CELLS 2 1999999999")), "bytes follow");
}

TEST(IoBadInput, AbsurdMshCounts) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh41, "1 12 1 12\n", "1 999999999 1 999999999\n")), "bytes follow");
  expect_hex_read_error(d.write("b.msh", edit(kMsh22, "$Elements\n2\n", "$Elements\n2000000000\n")), "bytes follow");
}

TEST(IoBadInput, AbsurdMeditCount) {
  TempDir d;
  expect_hex_read_error(d.write("a.mesh", edit(kMedit, "Vertices\n12", "Vertices\n2000000000")), "bytes follow");
}

TEST(IoBadInput, BinaryMshIsRejected) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh41, "4.1 0 8", "4.1 1 8")), "binary MSH is not supported");
}

TEST(IoBadInput, MshVersion40IsRejected) {
  TempDir d;
  expect_hex_read_error(d.write("a.msh", edit(kMsh41, "4.1 0 8", "4 0 8")), "MSH version '4' is not supported");
}

TEST(IoBadInput, MeditDimension2IsRejected) {
  TempDir d;
  expect_hex_read_error(d.write("a.mesh", edit(kMedit, "Dimension 3", "Dimension 2")), "only 3D meshes");
}

TEST(IoBadInput, TetReaderRejectsHexMesh) {
  TempDir d;
  std::string path = d.write("a.vtk", kVtk);
  std::string msg = test::error_of([&] { io::read_tet_mesh(path); });
  EXPECT_NE(msg.find(path), std::string::npos);
  EXPECT_NE(msg.find("not a tetrahedral mesh"), std::string::npos) << msg;
}

TEST(IoBadInput, ZeroPointsFollowedByCoordinates) {
  TempDir d;
  // Found by fuzz_vtk: "POINTS 0" used to take the address of an empty array's element.
  expect_hex_read_error(d.write("a.vtk", edit(kVtk, "POINTS 12", "POINTS 0")), "unexpected keyword '0'");
}
