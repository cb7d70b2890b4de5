// funsheet generate on polyhedral models written by others (../shared/external/models,
// SOURCES.md): the generator's acceptance (issue 5) on inputs we did not design. Skips
// with a message when ../shared is absent. Each case asserts what the paper's definitions
// demand of the output (Def. 14 after step 4 and for the blocks, a valid positive block
// mesh, no kept sheet), and the block count where it follows from the model by hand:
// a block mesh whose sheets are exactly the fun sheets has one hex per triple of sheets
// meeting at a point; with one level 1 sheet per surface and no other sheet, that is one
// block per 3-valent corner (tetrahedron 4, cube 8, dodecahedron 20).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct External {
  const char* file;    // under external/models
  const char* rules;   // --rules
  int level1, level2, level3;  // fun sheets inserted (by hand, see each case)
  int blocks;          // expected block count, -1 when no hand derivation
};

void PrintTo(const External& e, std::ostream* os) { *os << e.file << " --rules " << e.rules; }

// Levels by hand: a convex polyhedron whose corners are all 3-valent classifies every curve
// Type 1 (V3A everywhere) so it gets one level 1 sheet per face and nothing else. cgal/P
// (an extruded P, genus 1) has concave curves; we assert only the definitions there.
const External kModels[] = {
    {"geomview/tetra.off", "paper", 4, 0, 0, 4},
    {"geomview/cube.off", "paper", 6, 0, 0, 8},
    {"trimesh/box.obj", "paper", 6, 0, 0, 8},
    {"trimesh/unit_cube.STL", "paper", 6, 0, 0, 8},
    {"geomview/dodec.off", "paper", 12, 0, 0, 20},
    // A box with a square pocket: 6 outer faces (level 1); the 4 walls glued by their
    // Type 2 concave edges, continued as a tube under the pocket (level 2), and the floor
    // continued as a ring around it (level 2); level 3: the two diagonal planes of the
    // cycles through the pocket corners (one cut each, two sheets each) + the tube + the
    // ring.
    {"trimesh/origin_inside.STL", "paper", 6, 2, 6, -1},
    {"gmds_mambo_tets/B80.vtk", "paper", 6, 0, 0, 8},  // a box with slanted faces, tagged tets
    {"cgal/P.off", "paper", -1, -1, -1, -1},
    {"cgal/P.off", "derived", -1, -1, -1, -1},  // coplanar surfaces joined through the volume
    {"trimesh/wallhole.obj", "paper", -1, -1, -1, -1},
    // gmds' polycube (tagged tets, 388 tets): step 5's lookahead run takes every secondary
    // sheet (about 10 s).
    {"gmds_mambo_tets/polycubeShape.vtk", "derived", -1, -1, -1, -1},
    // Two slanted boxes joined along a wedge that closes at one 4-valent vertex (11
    // surfaces; its two concave curves meet there, with two convex ones between them). The
    // paper's table makes both concave curves Type 2: their surfaces glue in pairs (11 - 2
    // = 9 level 1 sheets), the two curves chain through the 4-valent vertex (the opposite
    // curve is Type 2 too) into one open cycle, closed by one cut: 2 level 3 sheets.
    // (Under --rules derived, where both stay Type 3, step 4 is not fundamental: four level 2
    // sheets meet at that vertex; docs/generator.md, "On models written by others".)
    {"nightmare_of_polycubes/conjoined_twins.stl", "paper", 9, 0, 2, -1},
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class GenerateExternal : public ::testing::TestWithParam<External> {};

TEST_P(GenerateExternal, FundamentalThenValidPositiveBlocks) {
  const External& m = GetParam();
  fs::path model = fs::path(FUNSHEET_SHARED_DIR) / "external" / "models" / m.file;
  if (!fs::exists(model)) GTEST_SKIP() << model << " absent (../shared/external is not here)";
  fs::path out = fs::temp_directory_path() / ("funsheet_generate_external_" + std::to_string(::getpid()) + "_" +
                                              fs::path(m.file).stem().string());
  fs::remove_all(out);
  fs::path err = out.string() + ".err";
  std::string cmd = std::string(FUNSHEET_BIN) + " generate " + model.string() + " -o " + out.string() + " --rules " +
                    m.rules + " --refine 2 --quiet 2> " + err.string();
  int status = std::system(cmd.c_str());
  std::string e = slurp(err);
  fs::remove(err);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << m.file << ": " << e;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["fundamental_mesh"]["fundamental"], true) << j["fundamental_mesh"]["violations"].dump();
  EXPECT_TRUE(j["extraction"]["kept"].empty()) << j["extraction"]["kept"].dump();
  EXPECT_EQ(j["block_mesh"]["fundamental"], true);
  EXPECT_EQ(j["block_mesh"]["inverted"], 0);
  EXPECT_GT(j["block_mesh"]["min_scaled_jacobian"].get<double>(), 0);
  EXPECT_GT(j["refined"]["min_scaled_jacobian"].get<double>(), 0);
  EXPECT_EQ(j["refined"]["hexes"].get<int>(), 8 * j["blocks"].get<int>());
  if (m.level1 >= 0) {
    EXPECT_EQ(j["fun_sheets"]["level1"], m.level1);
    EXPECT_EQ(j["fun_sheets"]["level2"], m.level2);
    EXPECT_EQ(j["fun_sheets"]["level3"], m.level3);
  }
  if (m.blocks >= 0) {
    EXPECT_EQ(j["blocks"], m.blocks);
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Models, GenerateExternal, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<External>& i) {
                           std::string n = std::string(i.param.file) + "_" + i.param.rules;
                           for (char& c : n)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace

// The status word and exit code of a written result (docs/generator.md): a result is
// "ok" only when nothing stays and nothing is inverted. Built by hand: the fields the
// status reads (the stop is an enum: no decision reads a message's text).
#include "generate/generate.hpp"

TEST(GenerateStatus, OkOnlyWithoutKeptSheetsAndInvertedHexes) {
  using funsheet::generate::GenerateResult;
  using funsheet::generate::result_status;
  using funsheet::generate::Stop;
  GenerateResult r;
  r.blocks_fundamental = true;
  r.blocks_quality.min_scaled_jacobian = r.refined_quality.min_scaled_jacobian = 0.5;
  r.refined_run = true;
  EXPECT_EQ(result_status(r), "ok");
  r.refined_quality.min_scaled_jacobian = -0.1;  // the blocks are valid, the refined mesh is not
  r.refined_quality.inverted = 3;
  EXPECT_EQ(result_status(r), "inverted");
  EXPECT_EQ(block_status(r), funsheet::generate::Status::ok);  // what the default chain judges
  EXPECT_NE(status_reason(r).find("step 6"), std::string::npos);
  r.refined_quality.min_scaled_jacobian = 0.5;
  r.refined_quality.inverted = 0;
  r.kept.push_back({});
  EXPECT_EQ(result_status(r), "kept_sheets");
  r.blocks_quality.min_scaled_jacobian = -0.1;  // kept sheets: the refined mesh is the block mesh
  r.blocks_quality.inverted = 3;
  EXPECT_EQ(result_status(r), "inverted");  // inverted hexes matter more than kept sheets
  r.blocks_smoothing_skipped = true;         // unless step 6 did not smooth the blocks
  EXPECT_EQ(result_status(r), "kept_sheets");
  r.blocks_smoothing_skipped = false;
  r.blocks_fundamental = false;
  EXPECT_EQ(result_status(r), "not_fundamental");
  r.stop = Stop::pillow_refused;
  r.failure = "the mesh after step 4 is not fundamental";  // the text decides nothing
  EXPECT_EQ(result_status(r), "pillow_refused");
  r.stop = Stop::not_fundamental;
  r.failure = "step 4 stopped: a pillow was refused";
  EXPECT_EQ(result_status(r), "not_fundamental");
}

// Metamorphic: trimesh's 7_8ths_cube.stl (float32 STL triangles of [-20,20]^3 minus the
// octant [0,20]^3) is, up to a similarity and a reflection, corpus/notch.off ([0,2]^3 minus
// [0,1]^3, polygons). The decomposition depends only on the solid: the same fun sheets per
// level and the same block count, whatever the triangulation and the rounding of the STL.
TEST(GenerateExternalMatch, SevenEighthsCubeIsTheCorpusNotch) {
  fs::path stl = fs::path(FUNSHEET_SHARED_DIR) / "external/models/trimesh/7_8ths_cube.stl";
  if (!fs::exists(stl)) GTEST_SKIP() << stl << " absent";
  auto run = [](const std::string& model, const std::string& name) {
    fs::path out = fs::temp_directory_path() / ("funsheet_generate_match_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(out);
    std::string cmd = std::string(FUNSHEET_BIN) + " generate " + model + " -o " + out.string() +
                      " --rules derived --refine 1 --quiet 2>/dev/null";
    int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << model;
    nlohmann::json j = fs::exists(out / "report.json") ? nlohmann::json::parse(slurp(out / "report.json")) : nlohmann::json{};
    fs::remove_all(out);
    return j;
  };
  nlohmann::json a = run(stl.string(), "stl"), b = run(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/notch.off", "notch");
  ASSERT_TRUE(a.contains("blocks") && b.contains("blocks"));
  for (const char* l : {"level1", "level2", "level3"}) EXPECT_EQ(a["fun_sheets"][l], b["fun_sheets"][l]) << l;
  EXPECT_EQ(a["blocks"], b["blocks"]);
  EXPECT_EQ(a["status"], "ok");
}

namespace {

/// `funsheet classify external/models/FILE ARGS --json`: its exit code and JSON (present:
/// false when ../shared/external is not here).
struct ClassifyRun {
  bool present = false;
  int exit_code = -1;
  nlohmann::json json;
};

ClassifyRun classify_external(const std::string& file, const std::string& args) {
  ClassifyRun r;
  const fs::path model = fs::path(FUNSHEET_SHARED_DIR) / "external/models" / file;
  if (!fs::exists(model)) return r;
  r.present = true;
  const fs::path out = fs::temp_directory_path() /
                       ("funsheet_classify_" + std::to_string(::getpid()) + "_" + model.stem().string() + ".json");
  const std::string cmd = std::string(FUNSHEET_BIN) + " classify " + model.string() + " " + args + " --json > " + out.string();
  r.exit_code = WEXITSTATUS(std::system(cmd.c_str()));
  r.json = nlohmann::json::parse(slurp(out));
  fs::remove(out);
  return r;
}

}  // namespace

// gmds' B36 under the derived table: pairs of surfaces whose extensions lie on one plane,
// facing the same way, over part of one region (e.g. z = -1: surfaces 7 and 16, whose
// sections differ only by a notch one of them is blocked at). Two level 2 sheets along one
// another cannot be built; it was refused in the PLC ("triangles 3348 and 7071 are the same"),
// it is now refused at classification (a plan that cannot be built: exit 2), naming the surfaces.
// B36 (gmds/MAMBO, a tet mesh): surfaces 2 and 13 are two pentagons on the plane x = -5,
// both facing +x, mirror images of each other across z = 0 (S2 above z = 1, S13 below
// z = -1; their corners read off `funsheet model`). Each is continued into the volume past its
// concave curves, and the two continuations run over one another on that plane: one level 2
// sheet captures both (Fig. 7b), along one extension cut. The cut is the plane's section of the
// solid beside the curves, so it must not cover the faces themselves (the solid is on one side
// of them only): S13's centre (-5, 0, -4) and S2's (-5, 0, 8) lie in no polygon of it.
TEST(GenerateExternalClassify, OverlappingCoplanarExtensionsShareOneSheetAndCut) {
  const ClassifyRun run = classify_external("gmds_mambo_tets/B36.vtk", "--rules derived --solver exact");
  if (!run.present) GTEST_SKIP() << "gmds_mambo_tets/B36.vtk absent";
  ASSERT_EQ(run.exit_code, 0);
  const nlohmann::json& j = run.json;
  EXPECT_TRUE(j["valid"].get<bool>());
  for (const auto& p : j["problems"]) ADD_FAILURE() << p;
  const nlohmann::json* both = nullptr;
  for (const auto& f : j["fun_sheets"])
    if (f["level"] == 2 && f["surfaces"] == nlohmann::json::array({2, 13})) both = &f;
  ASSERT_NE(both, nullptr) << "no level 2 sheet of surfaces 2 and 13";
  ASSERT_EQ((*both)["cuts"].size(), 1u);
  const auto& cut = j["cuts"][(*both)["cuts"][0].get<int>()];
  EXPECT_EQ(cut["kind"], "extension");
  EXPECT_GE(cut["curves"].size(), 2u) << "the merged cut names the Type 3 curves of both surfaces";
  // Point in polygon in the (y, z) plane (every polygon lies on x = -5).
  auto covers = [&](double y, double z) {
    for (const auto& q : cut["polygons"]) {
      bool in = false;
      for (size_t k = 0; k < q.size(); ++k) {
        const double y0 = q[k][1], z0 = q[k][2], y1 = q[(k + 1) % q.size()][1], z1 = q[(k + 1) % q.size()][2];
        if ((z0 > z) != (z1 > z) && y < y0 + (z - z0) * (y1 - y0) / (z1 - z0)) in = !in;
      }
      if (in) return true;
    }
    return false;
  };
  for (const auto& q : cut["polygons"])
    for (const auto& p : q) EXPECT_NEAR(p[0].get<double>(), -5.0, 1e-9);
  EXPECT_FALSE(covers(0, -4)) << "the cut covers surface 13";
  EXPECT_FALSE(covers(0, 8)) << "the cut covers surface 2";
  EXPECT_TRUE(covers(0, 0)) << "the cut misses the strip between the two faces, inside the solid";
  EXPECT_TRUE(covers(6, 0)) << "the cut misses the solid beside the faces";
}

// A cut refused with its geometric reason (issue: "empty section" alone named none). The STL
// tray with a step under the paper's table (greedy) makes the chain 7-12 Type 2: curve C11
// from (1, 1.2, 3) to (1, 1.1, 1), between the curved top S2 and the face S5 on the plane x = 1
// (outward normal +x: the solid lies at x < 1 there). The cycle's points lie on S5's plane,
// which bounds the solid, so the plane has no part of the solid inside the polygon the cycle
// bounds: the problem says so, with the plane.
TEST(GenerateExternalClassify, ACycleCutWithNothingOfTheSolidOnItsPlaneSaysWhy) {
  const ClassifyRun run = classify_external("nightmare_of_polycubes/cuboid_tray_with_step.stl", "--rules paper --solver greedy");
  if (!run.present) GTEST_SKIP() << "cuboid_tray_with_step.stl absent";
  const nlohmann::json& j = run.json;
  bool found = false;
  for (const auto& p : j["problems"]) {
    const std::string s = p.get<std::string>();
    if (s.find("cut of cycle 7-12: empty section: the cycle's plane (normal (1, 0, 0) through (1, ") != std::string::npos &&
        s.find("meets the solid nowhere inside the polygon the cycle bounds") != std::string::npos)
      found = true;
  }
  EXPECT_TRUE(found) << j["problems"].dump();
}

// Cuts that end on one curve and make one sheet together (issue 19). nightmare_of_polycubes'
// 7-connected polycube (`funsheet model`) has a knife-edge notch: C15 from (5, 0, 5) to
// (5, 5, 5), concave at 337 degrees between S7 and S11. The exact solver with the derived
// table makes four cuts meet it: cuts 6 and 7 (S11's and S7's planes continued across C15),
// and cuts 4 (S3's plane z = 5, continued across C1) and 8 (S8's plane x = 5, across C18),
// which both end on C15 and make the level 2 sheet L2#3 {S3, S8, cut 4, cut 8}. Cuts 6 and
// 9 (S12's plane across C18) meet inside the solid, along (4.8, 0, 4)-(5, 5, 5), and make one
// bent sheet. Step 4 used to stop:
//  - L2#2 {S2, S7, cut 5, cut 7} puts a layer round C15 whose side face there continues both
//    cut 4 and cut 8 (each may still need to reach C15 alone); L2#3 listed that face twice
//    ("duplicate_face"). A sheet is now the sum of its parts modulo 2: the two cuts meet at
//    the layer's inner edge, and the face is not on it.
//  - a layer across the fold of cuts 6 and 9 gave its side face the bit of a cut with two
//    faces at the twin edge, and the sides of the hexes there disagreed ("both hexes at a
//    quad of cut 7 lie on one side of it"). A side face now continues a cut only when the cut
//    has an odd number of faces at the twin edge, and a quad's side is read from the cut of
//    the sheet whose plane separates its hexes.
// Asserted: step 4 pillows all 22 fun sheets of the plan (7 of level 1, 3 of level 2, 12 of
// level 3), one progress line each. The mesh is then not fundamental at the valence 7 vertex
// (5, 5, 5), where cut 0's border passes from C13 (on S2) onto S8, two surfaces that meet
// only at that vertex (docs/generator.md, "On models written by others").
TEST(GenerateExternalPillow, CutsEndingOnOneNotchArePillowedAsOneSheet) {
  const fs::path stl = fs::path(FUNSHEET_SHARED_DIR) / "external/models/nightmare_of_polycubes/7-connected.stl";
  if (!fs::exists(stl)) GTEST_SKIP() << stl << " absent";
  const fs::path out = fs::temp_directory_path() / ("funsheet_generate_7connected_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path err = out.string() + ".err";
  const std::string cmd = std::string(FUNSHEET_BIN) + " generate " + stl.string() + " -o " + out.string() +
                          " --solver exact --rules derived --refine 1 2> " + err.string();
  std::system(cmd.c_str());
  const std::string e = slurp(err);
  fs::remove(err);
  ASSERT_TRUE(fs::exists(out / "report.json")) << e;
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  fs::remove_all(out);
  EXPECT_EQ(j["fun_sheets"]["level1"], 7);
  EXPECT_EQ(j["fun_sheets"]["level2"], 3);
  EXPECT_EQ(j["fun_sheets"]["level3"], 12);
  EXPECT_NE(j["status"], "pillow_refused") << j["failure"];
  int pillowed = 0;
  for (size_t at = e.find("step 4: pillowed"); at != std::string::npos; at = e.find("step 4: pillowed", at + 1))
    ++pillowed;
  EXPECT_EQ(pillowed, 22) << e;
  EXPECT_TRUE(j.contains("fundamental_mesh")) << e;
}

// The default chain runs steps 2-5 once per set of curve types (generate/chain.cpp): the
// vertex table only judges an assignment, and the cuts and sheets follow from the types, so a
// later link with an earlier one's types would repeat that run to the same end. The STEP tray
// with a step: exact/derived and greedy/derived give the same types (`funsheet classify` with
// each), and step 4 stops at the same sheet (docs/generator.md, "On models written by
// others"). Asserted: one step 2 (one "step 2:" progress line per run), and greedy/derived's
// attempt gives exact/derived's outcome, saying so.
TEST(GenerateExternalChain, ALinkWithAnEarlierLinksCurveTypesIsNotRunAgain) {
  const fs::path step = fs::path(FUNSHEET_SHARED_DIR) / "external/models/nightmare_of_polycubes/cuboid_tray_with_step.step";
  if (!fs::exists(step)) GTEST_SKIP() << step << " absent";
  const ClassifyRun a = classify_external("nightmare_of_polycubes/cuboid_tray_with_step.step", "--rules derived --solver exact");
  const ClassifyRun b = classify_external("nightmare_of_polycubes/cuboid_tray_with_step.step", "--rules derived --solver greedy");
  ASSERT_TRUE(a.json["valid"].get<bool>() && b.json["valid"].get<bool>());
  ASSERT_EQ(a.json["curves"], b.json["curves"]) << "the two links no longer give the same types: pick another model";
  const fs::path out = fs::temp_directory_path() / ("funsheet_generate_tray_chain_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path err = out.string() + ".err";
  std::system((std::string(FUNSHEET_BIN) + " generate " + step.string() + " -o " + out.string() + " 2> " + err.string()).c_str());
  const std::string e = slurp(err);
  fs::remove(err);
  ASSERT_TRUE(fs::exists(out / "report.json")) << e;
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  fs::remove_all(out);
  int step2 = 0;
  for (size_t at = e.find("step 2:"); at != std::string::npos; at = e.find("step 2:", at + 1)) ++step2;
  EXPECT_EQ(step2, 1) << e;
  const auto& chain = j["classification_chain"];
  ASSERT_EQ(chain.size(), 4u);
  EXPECT_EQ(chain[2]["solver"], "exact");
  EXPECT_EQ(chain[3]["solver"], "greedy");
  EXPECT_EQ(chain[3]["rules"], "derived");
  EXPECT_EQ(chain[3]["outcome"], "pillow_refused");
  EXPECT_EQ(chain[3]["reason"].get<std::string>().rfind("the same curve types as exact/derived (", 0), 0u) << chain[3]["reason"];
}

// Axial planes of a faceted model are fitted to its rounded points (model/brep_build.cpp): in
// trimesh's angle block (a float STL, symmetric about x = 0), the circle C30 between S1 and S11
// gets the plane x = 4.09e-7, and the seven circles of the bores on the symmetry plane x = 0
// (`funsheet model --json`'s curves 31-37). Two sheets 4e-7 apart made PLC points 1e-15 apart
// (the PLC refused, after minutes). Asserted: one axial cut normal to x, on x = 0 to within
// 1e-12, along C30 and the seven others.
TEST(GenerateExternalClassify, AxialPlanesWithinRoundingOfOneAnotherAreOneCut) {
  const ClassifyRun run = classify_external("trimesh/angle_block.STL", "");
  if (!run.present) GTEST_SKIP() << "trimesh/angle_block.STL absent";
  ASSERT_EQ(run.exit_code, 0);
  int along_x = 0;
  for (const auto& c : run.json["cuts"]) {
    if (c["kind"] != "axial" || std::abs(std::abs(c["normal"][0].get<double>()) - 1) > 1e-9) continue;
    ++along_x;
    EXPECT_NEAR(c["offset"].get<double>(), 0, 1e-12);
    std::vector<int> curves = c["curves"].get<std::vector<int>>();
    std::sort(curves.begin(), curves.end());
    EXPECT_EQ(curves, (std::vector<int>{30, 31, 32, 33, 34, 35, 36, 37}));
  }
  EXPECT_EQ(along_x, 1) << run.json["cuts"].dump().substr(0, 2000);
}
