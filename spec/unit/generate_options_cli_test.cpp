// funsheet generate reads its model as `funsheet model` does (--segment, --feature-angle;
// docs/commands.md), prints step 6's rounds, and refines a kept_sheets result at k = 1 only
// (docs/generator.md, "Step 6"). The model: the unit cube as a triangle OBJ (12 triangles).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CliRun {
  int code;
  std::string err;
};

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("funsheet_generate_options_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

CliRun run(const std::string& args) {
  const fs::path err = scratch() / "err.txt";
  const std::string cmd = std::string(FUNSHEET_BIN) + " " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

json report(const fs::path& out) {
  std::ifstream in(out / "report.json");
  return json::parse(in);
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

const std::string& cube_obj() {
  static const std::string path = [] {
    const fs::path p = scratch() / "cube_tri.obj";
    std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                        "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                        "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    return p.string();
  }();
  return path;
}

/// A square torus, triangles: [0,3]^2 x [0,1] minus the hole [1,2]^2 x [0,1]. Under
/// --feature-angle 100 it is one surface of genus 1 and no curve: its fun sheet gives no hex,
/// and no plane is planned for it (a sphere's three would not cut the hole's ring), so step 5
/// keeps secondary sheets.
const std::string& square_torus_obj() {
  static const std::string path = [] {
    const fs::path p = scratch() / "square_torus.obj";
    std::ofstream(p) << "v 0 0 0\nv 3 0 0\nv 3 3 0\nv 0 3 0\nv 0 0 1\nv 3 0 1\nv 3 3 1\nv 0 3 1\n"
                        "v 1 1 0\nv 2 1 0\nv 2 2 0\nv 1 2 0\nv 1 1 1\nv 2 1 1\nv 2 2 1\nv 1 2 1\n"
                        "f 1 2 6\nf 1 6 5\nf 10 9 13\nf 10 13 14\nf 5 6 14\nf 5 14 13\nf 2 1 9\nf 2 9 10\n"
                        "f 2 3 7\nf 2 7 6\nf 11 10 14\nf 11 14 15\nf 6 7 15\nf 6 15 14\nf 3 2 10\nf 3 10 11\n"
                        "f 3 4 8\nf 3 8 7\nf 12 11 15\nf 12 15 16\nf 7 8 16\nf 7 16 15\nf 4 3 11\nf 4 11 12\n"
                        "f 4 1 5\nf 4 5 8\nf 9 12 16\nf 9 16 13\nf 8 5 13\nf 8 13 16\nf 1 4 12\nf 1 12 9\n";
    return p.string();
  }();
  return path;
}

}  // namespace

// Under auto (the feature angle) and polygons alike the cube is 6 surfaces and 12 curves: 8
// blocks, and step 6 prints its round. With --feature-angle 100 the 90-degree edges are no
// curves: one surface of genus 0, whose fun sheet alone gives no block; the three planes
// planned through its centre give the cube-sphere's 7 (classify/cycles.hpp, add_axial_cuts).
TEST(GenerateOptionsCli, SegmentAndFeatureAngleReachTheModelReading) {
  for (const std::string seg : {"", " --segment polygons", " --segment auto --feature-angle 20"}) {
    const fs::path out = scratch() / "cube";
    fs::remove_all(out);
    CliRun r = run("generate " + cube_obj() + " -o " + out.string() + " --refine 1" + seg);
    ASSERT_EQ(r.code, 0) << seg << "\n" << r.err;
    const json j = report(out);
    EXPECT_EQ(j["classification"]["curves"].size(), 12u) << seg;
    EXPECT_EQ(j["blocks"], 8) << seg;
    EXPECT_NE(r.err.find("step 6: round 1: 1..1 divisions per block sheet, 8 hexes, Hausdorff"), std::string::npos)
        << r.err;
    EXPECT_FALSE(j["refined"].contains("skipped_reason"));
  }
  const fs::path out = scratch() / "one_surface";
  fs::remove_all(out);
  CliRun r = run("generate " + cube_obj() + " -o " + out.string() +
                 " --segment feature-angle --feature-angle 100 --refine 1 --hausdorff-tolerance 0");
  EXPECT_EQ(r.code, 0) << r.err;
  const json j = report(out);
  EXPECT_TRUE(j["classification"]["curves"].empty());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["fun_sheets"]["level1"], 1);
  EXPECT_EQ(j["fun_sheets"]["planned"], 3);
  EXPECT_EQ(j["blocks"], 7);
}

// A kept_sheets result goes through no Hausdorff round: k = 1, the refined mesh is the block
// mesh, report.json says why, and so does stderr (the warning line even with --quiet).
TEST(GenerateOptionsCli, KeptSheetsAreRefinedAtOneDivisionOnly) {
  const fs::path out = scratch() / "kept";
  fs::remove_all(out);
  const std::string args =
      "generate " + square_torus_obj() + " -o " + out.string() + " --segment feature-angle --feature-angle 100";
  CliRun r = run(args);
  ASSERT_EQ(r.code, 3) << r.err;
  const json j = report(out);
  ASSERT_EQ(j["status"], "kept_sheets");
  // The progress line names the sheets kept and the block mesh's hexes, as report.json does.
  const std::string line = "step 6: " + std::to_string(j["extraction"]["kept"].size()) +
                           " secondary sheets kept (status kept_sheets): refined at k = 1 only (" +
                           std::to_string(j["blocks"].get<int>()) + " hexes), no Hausdorff rounds\n";
  EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
  const json& f = j["refined"];
  EXPECT_EQ(f["k"], 1);
  EXPECT_EQ(f["rounds"], 0);
  EXPECT_EQ(f["hexes"], j["blocks"]);
  EXPECT_TRUE(f["hausdorff"].is_null());
  EXPECT_NE(f["skipped_reason"].get<std::string>().find("secondary sheets kept"), std::string::npos);
  EXPECT_LE(j["blocks"].get<int>(), 500);  // small enough to smooth
  EXPECT_TRUE(j["block_mesh"]["smoothed"].get<bool>());
  CliRun quiet = run(args + " --quiet");
  EXPECT_EQ(quiet.code, 3);
  EXPECT_EQ(lines(quiet.err), 1) << quiet.err;
  EXPECT_NE(quiet.err.find("mesh.vtk is the block mesh, refined at k = 1 only"), std::string::npos) << quiet.err;
}

// Over 500 kept "blocks" (a finer tet mesh), the block mesh is not smoothed either.
TEST(GenerateOptionsCli, ManyKeptBlocksAreNotSmoothed) {
  const fs::path out = scratch() / "kept_many";
  fs::remove_all(out);
  CliRun r = run("generate " + square_torus_obj() + " -o " + out.string() +
                 " --segment feature-angle --feature-angle 100 --max-volume 0.02 --quiet");
  ASSERT_EQ(r.code, 3) << r.err;
  const json j = report(out);
  EXPECT_EQ(j["status"], "kept_sheets");
  EXPECT_GT(j["blocks"].get<int>(), 500);
  EXPECT_FALSE(j["block_mesh"]["smoothed"].get<bool>());
  EXPECT_EQ(j["block_mesh"]["min_scaled_jacobian"], j["block_mesh"]["before_smoothing"]["min_scaled_jacobian"]);
  EXPECT_NE(j["refined"]["skipped_reason"].get<std::string>().find("not smoothed"), std::string::npos);
}

TEST(GenerateOptionsCli, BadModelOptionsExitTwoWithOneLine) {
  const fs::path out = scratch() / "bad";
  for (const std::string bad :
       {"--segment sideways", "--feature-angle 200", "--feature-angle abc", "--circle-sectors 6", "--circle-sectors x"}) {
    fs::remove_all(out);
    CliRun r = run("generate " + cube_obj() + " -o " + out.string() + " " + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(lines(r.err), 1) << bad << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("funsheet: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}
