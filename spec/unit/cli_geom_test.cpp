// The refine, smooth and quality commands: exit codes, JSON fields, no output on failure,
// labels carried through files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "io/face_labels.hpp"
#include "geom_generators.hpp"
#include "io/mesh_io.hpp"
#include "mesh/grid.hpp"
#include "ops/quality.hpp"

using namespace funsheet;
namespace fs = std::filesystem;

namespace {

struct CmdResult {
  int code;
  std::string out, err;
};

CmdResult run(const std::string& args, const fs::path& dir) {
  fs::path err = dir / "stderr.txt";
  std::string cmd = std::string(FUNSHEET_BIN) + " " + args + " 2>" + err.string();
  CmdResult r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  return r;
}

class CliGeom : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("funsheet_cli_geom_" + std::to_string(getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
};

// 2 x 1 x 1 grid with hex 0 collapsed at a corner (see quality_test): min 0, mean 0.5.
HexMesh collapsed() {
  HexMesh m = box_grid(2, 1, 1);
  m.nodes[m.hexes[0][4]] = m.nodes[m.hexes[0][0]];
  return m;
}

// A 4^3 unit-cube grid with 3 interior nodes moved by about a cell: inverted hexes.
HexMesh tangled() {
  HexMesh m = box_grid(4, 4, 4);
  auto id = [](int i, int j, int k) { return Index((k * 5 + j) * 5 + i); };
  m.nodes[id(1, 1, 1)] += Vec3{0.3, 0.3, 0.3};
  m.nodes[id(2, 2, 2)] += Vec3{-0.3, 0.25, -0.3};
  m.nodes[id(3, 2, 1)] += Vec3{0.0, -0.3, 0.28};
  return m;
}

}  // namespace

TEST_F(CliGeom, QualityJsonFields) {
  io::write_hex_mesh(path("c.vtk"), collapsed());
  CmdResult r = run("quality " + path("c.vtk") + " --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hexes"], 2);
  EXPECT_DOUBLE_EQ(j["min_scaled_jacobian"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["mean_scaled_jacobian"].get<double>(), 0.5);
  EXPECT_EQ(j["inverted"], 1);
  EXPECT_EQ(j["worst_hex"], 0);
  ASSERT_EQ(j["histogram"].size(), size_t(kHistogramBins));
  int total = 0;
  for (auto& b : j["histogram"]) total += b["count"].get<int>();
  EXPECT_EQ(total, 2);
  EXPECT_DOUBLE_EQ(j["histogram"][0]["lower"].get<double>(), -1.0);
  // Text output names the same numbers.
  CmdResult t = run("quality " + path("c.vtk"), dir);
  EXPECT_EQ(t.code, 0);
  EXPECT_NE(t.out.find("inverted 1"), std::string::npos);
}

TEST_F(CliGeom, QualityOfAMissingFileFailsNamingIt) {
  CmdResult r = run("quality " + path("nope.vtk"), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nope.vtk"), std::string::npos) << r.err;
}

TEST_F(CliGeom, RefineWritesKCubedHexesAndCarriesLabels) {
  HexMesh m = box_grid(2, 1, 1);
  io::Fields f;
  f.cell = io::face_label_fields(funsheet::testing::box_side_labels(m));
  io::write_hex_mesh(path("m.vtk"), m, f);
  CmdResult r = run("refine " + path("m.vtk") + " -k 3 -o " + path("r.vtk") + " --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hexes"], 2 * 27);
  EXPECT_EQ(j["nodes"], 7 * 4 * 4);  // the 6 x 3 x 3 grid
  EXPECT_EQ(j["labels_carried"], true);
  io::Fields back;
  HexMesh out = io::read_hex_mesh(path("r.vtk"), nullptr, &back);
  EXPECT_EQ(out.num_hexes(), 54);
  FaceLabels l = io::labels_from_fields(back, out, "r.vtk");
  ASSERT_EQ(l.size(), 54u);
  // Boundary faces of the 6 x 3 x 3 grid: 2 (18 + 9 + 18) = 90, all labelled 0..5.
  Topology t = build_topology(out);
  EXPECT_EQ(t.boundary_faces.size(), 90u);
  for (Index bf : t.boundary_faces) {
    int lab = l[t.face_hexes[bf][0].hex][t.face_hexes[bf][0].local];
    EXPECT_TRUE(lab >= 0 && lab < 6);
  }
}

TEST_F(CliGeom, RefineRefusesBadKAndWritesNothing) {
  io::write_hex_mesh(path("m.vtk"), box_grid(1, 1, 1));
  for (std::string k : {"0", "-2"}) {
    CmdResult r = run("refine " + path("m.vtk") + " -k " + k + " -o " + path("r.vtk"), dir);
    EXPECT_NE(r.code, 0);
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(fs::exists(path("r.vtk")));
  }
  CmdResult r = run("refine " + path("m.vtk") + " -k 2 -o " + path("r.unknown"), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(path("r.unknown")));
}

TEST_F(CliGeom, SmoothUntanglesWithInferredSurfaces) {
  HexMesh m = tangled();
  ASSERT_GT(summarize_quality(m).inverted, 0);
  io::write_hex_mesh(path("t.vtk"), m);
  CmdResult r = run("smooth " + path("t.vtk") + " -o " + path("s.vtk") + " --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["labels"], "feature_angle");
  EXPECT_GT(j["before"]["inverted"].get<int>(), 0);
  EXPECT_EQ(j["after"]["inverted"], 0);
  EXPECT_EQ(j["valid"], true);
  // 8 box corners are vertices; 3 x 12 curve nodes; 6 x 9 surface nodes; 27 volume nodes.
  EXPECT_EQ(j["nodes"]["vertex"], 8);
  EXPECT_EQ(j["nodes"]["curve"], 36);
  EXPECT_EQ(j["nodes"]["surface"], 54);
  EXPECT_EQ(j["nodes"]["volume"], 27);
  io::Fields back;
  HexMesh s = io::read_hex_mesh(path("s.vtk"), nullptr, &back);
  auto q = summarize_quality(s);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_NEAR(q.min_scaled_jacobian, j["after"]["min_scaled_jacobian"].get<double>(), 1e-6);
  // Smoothing the output again with its carried labels keeps it valid.
  CmdResult again = run("smooth " + path("s.vtk") + " -o " + path("s2.vtk") + " --json", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  auto j2 = nlohmann::json::parse(again.out);
  EXPECT_EQ(j2["labels"], "face_labels");
  EXPECT_GE(j2["after"]["min_scaled_jacobian"].get<double>(),
            j2["before"]["min_scaled_jacobian"].get<double>());
}

TEST_F(CliGeom, SmoothAgainstTheCubeModel) {
  fs::path cube = fs::path(FUNSHEET_SOURCE_DIR) / "corpus" / "cube.off";
  if (!fs::exists(cube)) GTEST_SKIP() << "corpus/cube.off missing";
  io::write_hex_mesh(path("t.vtk"), tangled());
  CmdResult r = run("smooth " + path("t.vtk") + " --model " + cube.string() + " -o " + path("s.vtk") +
                  " --json",
              dir);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["labels"], "model");
  EXPECT_EQ(j["after"]["inverted"], 0);
  EXPECT_EQ(j["nodes"]["vertex"], 8);
}

TEST_F(CliGeom, SmoothRequireValidFailsWithoutOutput) {
  // A hex folded back over its neighbour (its far side moved inside the first hex): every
  // node is a corner of the boundary (a vertex, fixed), so it stays inverted; --require-valid
  // then exits 1 and writes nothing. (A single mirrored hex would not do: the readers
  // renumber a mirrored hex, docs/formats.md.)
  HexMesh m = box_grid(2, 1, 1, {2, 1, 1});
  for (auto& p : m.nodes)
    if (p.x > 1.5) p.x = 0.5;
  io::write_hex_mesh(path("inv.vtk"), m);
  CmdResult r = run("smooth " + path("inv.vtk") + " -o " + path("s.vtk") + " --require-valid --json", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_FALSE(fs::exists(path("s.vtk")));
  EXPECT_NE(r.err.find("inverted"), std::string::npos) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["valid"], false);
  // Without --require-valid the best effort is written, with a warning.
  CmdResult w = run("smooth " + path("inv.vtk") + " -o " + path("s.vtk"), dir);
  EXPECT_EQ(w.code, 0);
  EXPECT_TRUE(fs::exists(path("s.vtk")));
  EXPECT_NE(w.err.find("warning"), std::string::npos);
}

TEST_F(CliGeom, SmoothRejectsBadOptions) {
  io::write_hex_mesh(path("m.vtk"), box_grid(1, 1, 1));
  CmdResult r = run("smooth " + path("m.vtk") + " -o " + path("s.vtk") + " --method simplex", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("simplex"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("s.vtk")));
  CmdResult b = run("smooth " + path("m.vtk") + " -o " + path("s.vtk") + " --model " + path("none.off"), dir);
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("none.off"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("s.vtk")));
}
