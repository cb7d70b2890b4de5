// CLI tests of `funsheet thex`, `pillow` and `extract`: exit codes, JSON results, the faces
// file format, refusals that write nothing. Expected counts are derived in the comments.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dual/sheets.hpp"
#include "geom_generators.hpp"
#include "io/face_labels.hpp"
#include "io/mesh_io.hpp"
#include "mesh/grid.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"
#include "ops/tetgen.hpp"

using namespace funsheet;
namespace fs = std::filesystem;

namespace {

struct CliRun {
  int code = -1;
  std::string out, err;
};

class OpsCli : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("funsheet_ops_cli_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string p(const std::string& name) const { return (dir / name).string(); }

  CliRun run(const std::string& args) const {
    std::string cmd = std::string(FUNSHEET_BIN) + " " + args + " >" + p("stdout") + " 2>" + p("stderr");
    CliRun r;
    int st = std::system(cmd.c_str());
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    auto slurp = [](const std::string& f) {
      std::ifstream in(f);
      std::stringstream s;
      s << in.rdbuf();
      return s.str();
    };
    r.out = slurp(p("stdout"));
    r.err = slurp(p("stderr"));
    return r;
  }

  /// Writes a box grid with box-side labels (2*axis + max side) as face_labels.
  void write_box(const std::string& name, int nx, int ny, int nz, bool with_labels = true) const {
    HexMesh m = box_grid(nx, ny, nz, {double(nx), double(ny), double(nz)});
    io::Fields fields;
    if (with_labels) fields.cell = io::face_label_fields(funsheet::testing::box_side_labels(m));
    io::write_hex_mesh(p(name), m, fields);
  }
};

nlohmann::json parse(const CliRun& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (...) {
    ADD_FAILURE() << "not JSON: " << r.out << " / " << r.err;
    return {};
  }
}

}  // namespace

TEST_F(OpsCli, ThexOfATaggedCube) {
  Plc plc;
  plc.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  plc.facets = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  plc.facet_markers = {10, 11, 12, 13, 14, 15};
  TetMesh tets = tetrahedralize_plc(plc, {"Y"});
  io::write_tet_mesh(p("cube.vtk"), tets);
  CliRun r = run("thex " + p("cube.vtk") + " -o " + p("hex.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = parse(r);
  EXPECT_EQ(j["tets"], tets.tets.size());
  EXPECT_EQ(j["hexes"], 4 * tets.tets.size());
  io::Fields fields;
  HexMesh m = io::read_hex_mesh(p("hex.vtk"), nullptr, &fields);
  EXPECT_EQ(m.hexes.size(), 4 * tets.tets.size());
  // Each of the 12 boundary triangles (2 per square, Y) gives 3 hex faces with its marker.
  std::map<int, int> count;
  int arrays = 0;
  for (auto& f : fields.cell)
    if (f.name.rfind("face_label_", 0) == 0) {
      ++arrays;
      for (double v : f.values)
        if (v >= 0) ++count[static_cast<int>(v)];
    }
  EXPECT_EQ(arrays, 6);
  for (int s = 10; s <= 15; ++s) EXPECT_EQ(count[s], 6) << "surface " << s;
}

TEST_F(OpsCli, ThexOfABadFileFailsCleanly) {
  std::ofstream(p("bad.vtk")) << "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n";
  CliRun r = run("thex " + p("bad.vtk") + " -o " + p("hex.vtk"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.vtk"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("hex.vtk")));
}

TEST_F(OpsCli, PillowBoundaryAndSurface) {
  write_box("box.vtk", 2, 2, 2);
  // Whole boundary: 24 quads -> 8 + 24 hexes, 6 + 1 sheets.
  CliRun r = run("pillow " + p("box.vtk") + " --boundary -o " + p("p.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = parse(r);
  EXPECT_EQ(j["quads"], 24);
  EXPECT_EQ(j["hexes_after"], 32);
  EXPECT_EQ(j["sheets_before"], 6);
  EXPECT_EQ(j["sheets_after"], 7);
  EXPECT_EQ(j["labels_from_file"], true);
  // Surface 4 (z = 0) only: 4 quads.
  r = run("pillow " + p("box.vtk") + " --surface 4 -o " + p("s.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = parse(r);
  EXPECT_EQ(j["quads"], 4);
  EXPECT_EQ(j["hexes_after"], 12);
  // The output keeps its labels: pillowing surface 4 again works on the result.
  r = run("pillow " + p("s.vtk") + " --surface 4 -o " + p("s2.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(parse(r)["hexes_after"], 16);
  // Without face_labels (no face_label_k arrays), surfaces come from the feature angle.
  write_box("nolabels.vtk", 2, 2, 2, false);
  r = run("pillow " + p("nolabels.vtk") + " --surface 0 -o " + p("n.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(parse(r)["quads"], 4);
  EXPECT_EQ(parse(r)["labels_from_file"], false);
}

TEST_F(OpsCli, PillowFacesFileAndRefusal) {
  write_box("box.vtk", 4, 4, 4);
  // Node (i,j,k) of a 4x4x4 grid is (k*5 + j)*5 + i. Plane z = 2: quads (i,j)..(i+1,j+1).
  auto id = [](int i, int j, int k) { return (k * 5 + j) * 5 + i; };
  auto quad = [&](int i, int j) {
    return std::to_string(id(i, j, 2)) + " " + std::to_string(id(i + 1, j, 2)) + " " +
           std::to_string(id(i + 1, j + 1, 2)) + " " + std::to_string(id(i, j + 1, 2));
  };
  {
    std::ofstream f(p("plane.txt"));
    f << "# the plane z = 2\n\n";
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) f << quad(i, j) << "\n";
  }
  CliRun r = run("pillow " + p("box.vtk") + " --faces " + p("plane.txt") + " --side 1 -o " + p("p.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(parse(r)["hexes_after"], 64 + 16);
  EXPECT_EQ(parse(r)["sheets_after"], 13);
  // With a hex given for the side (hex 32 + 0 is the cell (0,0,2), above the plane).
  {
    std::ofstream f(p("plane_hex.txt"));
    f << quad(0, 0) << " 32\n";
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i || j) f << quad(i, j) << "\n";
  }
  r = run("pillow " + p("box.vtk") + " --faces " + p("plane_hex.txt") + " -o " + p("q.vtk"));
  EXPECT_EQ(r.code, 0) << r.err;
  // A hole (the quad at (1,1) missing): refused with its reason, nothing written, exit 1.
  {
    std::ofstream f(p("hole.txt"));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (!(i == 1 && j == 1)) f << quad(i, j) << "\n";
  }
  r = run("pillow " + p("box.vtk") + " --faces " + p("hole.txt") + " -o " + p("h.vtk") + " --json");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(parse(r)["refusal"], "hole");
  EXPECT_NE(r.err.find("hole"), std::string::npos);
  EXPECT_FALSE(fs::exists(p("h.vtk")));
  // Malformed faces files: one line naming the file and line, exit 2.
  std::ofstream(p("bad1.txt")) << quad(0, 0) << "\n1 2 x 4\n";
  r = run("pillow " + p("box.vtk") + " --faces " + p("bad1.txt") + " -o " + p("b.vtk"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad1.txt:2"), std::string::npos) << r.err;
  std::ofstream(p("bad2.txt")) << "0 1 2 3\n";  // not a face (0,1,2 are on a line)
  r = run("pillow " + p("box.vtk") + " --faces " + p("bad2.txt") + " -o " + p("b.vtk"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no face"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("b.vtk")));
}

TEST_F(OpsCli, ExtractAndRefusal) {
  write_box("box.vtk", 3, 2, 2);
  // Sheet 0 holds edge 0 = nodes (0,1): the x-layer x in [0,1] (4 hexes) -> 8 hexes left.
  CliRun r = run("extract " + p("box.vtk") + " --sheet 0 -o " + p("x.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = parse(r);
  EXPECT_EQ(j["sheet_hexes"], 4);
  EXPECT_EQ(j["hexes_after"], 8);
  EXPECT_TRUE(fs::exists(p("x.vtk")));
  // Protected: refused, nothing written.
  r = run("extract " + p("box.vtk") + " --sheet 0 --protect 0 -o " + p("y.vtk"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("protected"), std::string::npos);
  EXPECT_FALSE(fs::exists(p("y.vtk")));
  // A single hex: collapsing it merges opposite surfaces.
  write_box("one.vtk", 1, 1, 1);
  r = run("extract " + p("one.vtk") + " --sheet 0 -o " + p("z.vtk") + " --json");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(parse(r)["refusal"], "incompatible_entities");
  EXPECT_FALSE(fs::exists(p("z.vtk")));
  r = run("extract " + p("one.vtk") + " --sheet 7 -o " + p("z.vtk"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos);
}

TEST_F(OpsCli, ExtractAll) {
  // 3x2x2 labelled box: 3 + 2 + 2 sheets (layers). Every layer can go while its direction
  // has at least two layers; the last layer of a direction has both collapsed faces on the
  // boundary. So (3-1) + (2-1) + (2-1) = 4 extractions leave one hex and its 3 sheets.
  write_box("box.vtk", 3, 2, 2);
  CliRun r = run("extract " + p("box.vtk") + " --all -o " + p("all.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = parse(r);
  EXPECT_EQ(j["sheets_before"], 7);
  EXPECT_EQ(j["extracted"], 4);
  EXPECT_EQ(j["sheets_after"], 3);
  EXPECT_EQ(j["hexes_after"], 1);
  EXPECT_TRUE(fs::exists(p("all.vtk")));
  int ok = 0;
  for (auto& a : j["attempts"]) ok += a["extracted"].get<bool>();
  EXPECT_EQ(ok, 4);
  // Neither --sheet nor --all: one line, exit 2.
  r = run("extract " + p("box.vtk") + " -o " + p("none.vtk"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("give --sheet ID"), std::string::npos) << r.err;
}

TEST_F(OpsCli, ExtractASetAtOnce) {
  // 3x2x2 labelled box: the x-layer x in [0,1] (sheet 0, as above) and the y-layer y in
  // [0,1] (the sheet of edge (0, 4): nodes (0,0,0)-(0,1,0)) at once leave a 2x1x2 grid: 4
  // hexes, 3*2*3 = 18 nodes.
  write_box("box.vtk", 3, 2, 2);
  HexMesh m = box_grid(3, 2, 2, {3, 2, 2});
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  const Index y = s.edge_sheet[find_edge(m, t, 0, 4)];
  ASSERT_NE(y, 0);
  CliRun r = run("extract " + p("box.vtk") + " --sheets 0," + std::to_string(y) + " -o " + p("xy.vtk") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = parse(r);
  EXPECT_EQ(j["extracted"], true);
  EXPECT_EQ(j["hexes_after"], 4);
  EXPECT_EQ(j["labels"], "face_labels");
  HexMesh out = io::read_hex_mesh(p("xy.vtk"));
  EXPECT_EQ(out.num_hexes(), 4);
  EXPECT_EQ(out.num_nodes(), 18);
  // Every x-layer at once: no hex would stay (and the contraction would join the box's
  // corners x = 0 and x = 3, two model vertices: that defect comes first). Nothing written.
  std::vector<Index> xs;
  for (Index e = 0; e < t.num_edges(); ++e) {
    const auto& a = m.nodes[t.edges[e][0]];
    const auto& b = m.nodes[t.edges[e][1]];
    if (a.y == b.y && a.z == b.z && std::find(xs.begin(), xs.end(), s.edge_sheet[e]) == xs.end())
      xs.push_back(s.edge_sheet[e]);
  }
  ASSERT_EQ(xs.size(), 3u);
  r = run("extract " + p("box.vtk") + " --sheets " + std::to_string(xs[0]) + "," + std::to_string(xs[1]) + "," +
          std::to_string(xs[2]) + " -o " + p("none.vtk") + " --json");
  EXPECT_EQ(r.code, 1);
  j = parse(r);
  EXPECT_EQ(j["refusal"], "incompatible_entities");
  bool empty = false;
  for (auto& d : j["defects"]) empty = empty || d["code"] == "empty_result";
  EXPECT_TRUE(empty) << j["defects"].dump();
  EXPECT_FALSE(fs::exists(p("none.vtk")));
  // Bad ids and misplaced options: one line, non-zero, nothing written.
  r = run("extract " + p("box.vtk") + " --sheets 0,99 -o " + p("bad.vtk"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("bad.vtk")));
  r = run("extract " + p("box.vtk") + " --sheet 0 --model x.off -o " + p("bad.vtk"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--model goes with --sheets or --secondary"), std::string::npos) << r.err;
  r = run("extract " + p("box.vtk") + " --sheets 0 --secondary -o " + p("bad.vtk"));
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(p("bad.vtk")));
}
