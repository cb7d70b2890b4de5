// `funsheet check` and `funsheet sheets` through the binary (FUNSHEET_BIN): the JSON
// contract of issue 2, exit codes, the VTK output and bad input. Meshes are built in code
// and written with the io writers.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "figures.hpp"
#include "io/mesh_io.hpp"

using namespace funsheet;
using namespace funsheet::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct Proc {
  int code;
  std::string out, err;
};

// One scratch directory per test process: ctest runs these tests in parallel, and a
// shared stderr file let one test read another's (CI failure of CliCheck.BadInput).
fs::path scratch() {
  fs::path dir = fs::temp_directory_path() / ("funsheet_cli_check_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

Proc run(const std::string& args) {
  fs::path dir = scratch();
  std::string err = (dir / "stderr.txt").string();
  std::string cmd = std::string(FUNSHEET_BIN) + " " + args + " 2>" + err;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int status = pclose(p);
  std::ifstream e(err);
  std::string es((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  return {WEXITSTATUS(status), out, es};
}

std::string write_tmp(const std::string& name, const HexMesh& m) {
  fs::path dir = scratch();
  std::string p = (dir / name).string();
  io::write_hex_mesh(p, m);
  return p;
}

}  // namespace

// A 2x3x4 box grid: the counts of Def5_8/Def14 tests, fundamental, every surface captured
// at level 1, every curve with its fundamental chord(s) and 2 level 3 sheets.
TEST(CliCheck, JsonContractOnABoxGrid) {
  std::string mesh = write_tmp("box234.vtk", box_grid(2, 3, 4));
  Proc r = run("check " + mesh + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["hexes"], 24);
  EXPECT_EQ(j["nodes"], 3 * 4 * 5);
  EXPECT_EQ(j["edges"], 2 * 4 * 5 + 3 * 3 * 5 + 3 * 4 * 4);
  EXPECT_EQ(j["faces"], 3 * 3 * 4 + 2 * 4 * 4 + 2 * 3 * 5);
  EXPECT_EQ(j["boundary_faces"], 2 * (6 + 8 + 12));
  EXPECT_EQ(j["sheets"], 9);
  EXPECT_EQ(j["chords"], 6 + 12 + 8);
  EXPECT_EQ(j["self_intersecting_sheets"], 0);
  EXPECT_EQ(j["model"]["surfaces"], 6);
  EXPECT_EQ(j["model"]["curves"], 12);
  EXPECT_EQ(j["model"]["vertices"], 8);
  ASSERT_EQ(j["surfaces"].size(), 6u);
  for (const auto& s : j["surfaces"]) {
    ASSERT_EQ(s["captured_by"].size(), 1u);
    EXPECT_EQ(s["captured_by"][0]["level"], 1);
  }
  ASSERT_EQ(j["curves"].size(), 12u);
  for (const auto& c : j["curves"]) {
    EXPECT_EQ(c["surfaces"].size(), 2u);
    EXPECT_EQ(c["fundamental_chords"].size(), 1u);  // the edge column, on both sides
    EXPECT_EQ(c["level3_sheets"].size(), 2u);
  }
  EXPECT_EQ(j["fundamental"], true);
  EXPECT_TRUE(j["violations"].empty());
  EXPECT_EQ(j["validity"]["valid"], true);
  EXPECT_EQ(run("check " + mesh + " --require-fundamental").code, 0);
}

// THex of 2x2x2 Kuhn cubes is not fundamental: exit 0 for the check, 1 with
// --require-fundamental, 6 Def. 14 (1) violations naming the surfaces; the human summary
// says "fundamental (Def. 14): no".
TEST(CliCheck, NotFundamentalExitCodesAndViolations) {
  std::string mesh = write_tmp("thex_kuhn2.vtk", thex(kuhn_tets(2)));
  Proc r = run("check " + mesh + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["fundamental"], false);
  EXPECT_EQ(j["sheets"], 27);
  EXPECT_EQ(j["chords"], 98);
  int def14_1 = 0;
  for (const auto& v : j["violations"]) {
    EXPECT_TRUE(v.contains("definition") && v.contains("entity") && v.contains("reason"));
    if (v["definition"] == "Def. 14 (1)") {
      ++def14_1;
      EXPECT_EQ(v["entity"].get<std::string>().rfind("surface ", 0), 0u);
    }
  }
  EXPECT_EQ(def14_1, 6);
  EXPECT_EQ(run("check " + mesh + " --require-fundamental").code, 1);
  Proc h = run("check " + mesh);
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("fundamental (Def. 14): no"), std::string::npos) << h.out;
}

// sheets: the same ids as check; Fig. 5's mesh has one self-intersecting sheet (A, 5 hexes)
// touching 6 surfaces... A's hexes touch the 4 sides and the front and back.
TEST(CliSheets, JsonListsSheetsAndChords) {
  std::string mesh = write_tmp("fig5.vtk", fig5_self_intersecting());
  Proc r = run("sheets " + mesh + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  ASSERT_EQ(j["sheets"].size(), 4u);
  EXPECT_EQ(j["chords"].size(), 9u);
  int self = 0;
  for (const auto& s : j["sheets"]) {
    EXPECT_TRUE(s.contains("id") && s.contains("hexes") && s.contains("closed") && s.contains("surfaces_touched"));
    if (s["self_intersecting"].get<bool>()) {
      ++self;
      EXPECT_EQ(s["hexes"], 5);
      EXPECT_EQ(s["surfaces_touched"].size(), 6u);
    }
  }
  EXPECT_EQ(self, 1);
  // Same ids as check: the sheet check names as candidate for the top is the
  // self-intersecting one.
  json c = json::parse(run("check " + mesh + " --json").out);
  EXPECT_EQ(c["self_intersecting_sheets"], 1);
  bool named = false;
  for (const auto& s : c["surfaces"])
    if (s["captured_by"].empty() && !s["candidate_sheet"].is_null())
      named |= j["sheets"][s["candidate_sheet"].get<int>()]["self_intersecting"].get<bool>();
  EXPECT_TRUE(named);
}

// --vtk writes cell data (sheet ids per group, chord ids, levels, validity, scaled
// Jacobian) and point data (association); read back with the io reader.
TEST(CliCheck, VtkOutputCarriesSheetsAndAssociation) {
  std::string mesh = write_tmp("box222.vtk", box_grid(2, 2, 2));
  std::string out = (scratch() / "box222_check.vtk").string();
  fs::remove(out);
  ASSERT_EQ(run("check " + mesh + " --vtk " + out).code, 0);
  io::Fields f;
  HexMesh back = io::read_hex_mesh(out, nullptr, &f);
  EXPECT_EQ(back.num_hexes(), 8);
  std::set<std::string> cells, points;
  for (auto& x : f.cell) cells.insert(x.name);
  for (auto& x : f.point) points.insert(x.name);
  for (const char* n : {"sheet_0", "sheet_1", "sheet_2", "chord_0", "chord_1", "chord_2", "level_0",
                        "level_1", "level_2", "valid", "scaled_jacobian"})
    EXPECT_TRUE(cells.count(n)) << n;
  EXPECT_TRUE(points.count("entity_dim") && points.count("entity_id"));
  // In a 2x2x2 grid every sheet is a boundary layer: level 1 and 3 (bitmask 1 + 4).
  for (auto& x : f.cell)
    if (x.name == "level_0")
      for (double v : x.values) EXPECT_EQ(v, 5);
  // Corner node 0 is a vertex (dim 0); the centre node (13) is inside (dim 3).
  for (auto& x : f.point)
    if (x.name == "entity_dim") {
      EXPECT_EQ(x.values[0], 0);
      EXPECT_EQ(x.values[13], 3);
    }
}

// Bad input: missing file, unknown extension, impossible option, a non-manifold mesh:
// one line on stderr naming the file, non-zero exit, no output file.
TEST(CliCheck, BadInput) {
  Proc missing = run("check /nonexistent/mesh.vtk");
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("/nonexistent/mesh.vtk"), std::string::npos) << missing.err;
  // Usage errors (an option out of range, a missing or unknown argument): one line, exit 2.
  for (const std::string& args : {"check " + write_tmp("b.vtk", box_grid(1, 1, 1)) + " --feature-angle 500",
                                  std::string("check"), "check " + write_tmp("b.vtk", box_grid(1, 1, 1)) + " --bogus"}) {
    Proc usage = run(args);
    EXPECT_EQ(usage.code, 2) << args;
    EXPECT_EQ(std::count(usage.err.begin(), usage.err.end(), '\n'), 1) << args << "\n" << usage.err;
  }
  EXPECT_EQ(run("check --help").code, 0);
  // Two cubes sharing only an edge: that edge is in 4 boundary quads (non-manifold).
  HexMesh two = voxel_mesh({{0, 0, 0}, {1, 1, 0}});
  std::string p = write_tmp("edge_touch.vtk", two);
  std::string out = (scratch() / "never.vtk").string();
  fs::remove(out);
  Proc nm = run("check " + p + " --vtk " + out);
  EXPECT_EQ(nm.code, 2);
  EXPECT_NE(nm.err.find(p), std::string::npos) << nm.err;
  EXPECT_EQ(std::count(nm.err.begin(), nm.err.end(), '\n'), 1) << nm.err;
  EXPECT_FALSE(fs::exists(out));
  // --allow-invalid checks it anyway.
  EXPECT_EQ(run("check " + p + " --allow-invalid --json").code, 0);
}

// --model: the unit cube as an OFF file (6 quads, outward). A 2x2x2 grid of the unit cube
// associates with its 6 surfaces, 12 curves, 8 vertices, and is fundamental as with the
// inferred association. A grid of [0, 2]^3 lies mostly off the model: Def. 8 violations.
TEST(CliCheck, ModelFileAssociation) {
  fs::path dir = scratch();
  std::string off = (dir / "cube.off").string();
  {
    std::ofstream o(off);
    o << "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      << "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n";
  }
  std::string mesh = write_tmp("unit222.vtk", box_grid(2, 2, 2));
  Proc r = run("check " + mesh + " --model " + off + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["model"]["surfaces"], 6);
  EXPECT_EQ(j["model"]["curves"], 12);
  EXPECT_EQ(j["model"]["vertices"], 8);
  EXPECT_EQ(j["fundamental"], true) << j["violations"].dump();
  std::string big = write_tmp("big222.vtk", box_grid(2, 2, 2, {2, 2, 2}));
  json b = json::parse(run("check " + big + " --model " + off + " --json").out);
  EXPECT_EQ(b["fundamental"], false);
  bool def8 = false;
  for (const auto& v : b["violations"]) def8 |= v["definition"] == "Def. 8";
  EXPECT_TRUE(def8);
}
