// funsheet generate (issue 5): outputs, report.json's schema, progress lines, bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <algorithm>
#include <array>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/mesh_io.hpp"

namespace fs = std::filesystem;

namespace {

struct CmdResult {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("funsheet_generate_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

CmdResult run_funsheet(const std::string& args) {
  fs::path o = scratch("stdout.txt"), e = scratch("stderr.txt");
  std::string cmd = std::string(FUNSHEET_BIN) + " " + args + " > " + o.string() + " 2> " + e.string();
  CmdResult r;
  int s = std::system(cmd.c_str());
  r.code = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  fs::remove(o);
  fs::remove(e);
  return r;
}

std::string corpus(const std::string& m) { return std::string(FUNSHEET_SOURCE_DIR) + "/corpus/" + m; }

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(GenerateCli, HouseWritesBlocksMeshReportAndSteps) {
  fs::path out = scratch("house");
  CmdResult r = run_funsheet("generate " + corpus("house.off") + " -o " + out.string() + " --refine 2 --steps --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet
  ASSERT_TRUE(fs::exists(out / "report.json"));
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  // The classification object is classify --json's; both took the default chain's first
  // link (the paper's greedy and table) and say so in the same fields.
  CmdResult c = run_funsheet("classify " + corpus("house.off") + " --json");
  ASSERT_EQ(c.code, 0) << c.err;
  nlohmann::json cj = nlohmann::json::parse(c.out);
  for (const char* k : {"classification_choice", "classification_chain", "solver_used", "rule_used"}) {
    EXPECT_EQ(j[k], cj[k]) << k;
    cj.erase(k);
  }
  EXPECT_EQ(j["classification"], cj);
  EXPECT_EQ(j["rule_used"], "paper");
  EXPECT_EQ(j["classification_chain"].size(), 1u);
  // Fig. 15/16: 3 level 1 sheets (roof, walls, bottom), two cuts pillowed from both sides.
  EXPECT_EQ(j["fun_sheets"]["level1"], 3);
  EXPECT_EQ(j["fun_sheets"]["level2"], 0);
  EXPECT_EQ(j["fun_sheets"]["level3"], 4);
  EXPECT_EQ(j["fundamental_mesh"]["fundamental"], true);
  EXPECT_TRUE(j["fundamental_mesh"]["violations"].empty());
  EXPECT_GT(j["fundamental_mesh"]["hexes"].get<int>(), 0);
  EXPECT_TRUE(j["extraction"]["kept"].is_array());
  EXPECT_GT(j["extraction"]["extracted"].get<int>(), 0);
  // 4 quarters, each a triangular prism of 3 x 2 hexes.
  EXPECT_EQ(j["blocks"], 24);
  EXPECT_EQ(j["block_mesh"]["fundamental"], true);
  EXPECT_EQ(j["block_mesh"]["inverted"], 0);
  EXPECT_GT(j["block_mesh"]["min_scaled_jacobian"].get<double>(), 0);
  // Refined by 2: 8 hexes per block.
  EXPECT_EQ(j["refined"]["hexes"], 24 * 8);
  EXPECT_GT(j["refined"]["min_scaled_jacobian"].get<double>(), 0);
  EXPECT_LE(j["refined"]["min_scaled_jacobian"].get<double>(), j["refined"]["mean_scaled_jacobian"].get<double>());
  EXPECT_GE(j["refined"]["hausdorff"].get<double>(), 0);
  for (const char* k : {"classify", "tetrahedralize", "thex", "pillow", "extract", "smooth_blocks", "refine_smooth", "total"})
    EXPECT_TRUE(j["timings_s"].contains(k)) << k;
  // The meshes, read back.
  EXPECT_EQ(funsheet::io::read_hex_mesh((out / "blocks.vtk").string()).num_hexes(), 24);
  EXPECT_EQ(funsheet::io::read_hex_mesh((out / "mesh.vtk").string()).num_hexes(), 192);
  // Step 5 is one contraction of the whole secondary set: one round, nothing kept.
  EXPECT_EQ(j["extraction"]["method"], "set");
  EXPECT_EQ(j["extraction"]["rounds"].size(), 1u);
  EXPECT_EQ(j["extraction"]["extracted"], j["extraction"]["secondary"]);
  EXPECT_TRUE(j["extraction"]["rounds"][0]["defects"].empty());
  // One VTK per stage: tets, THex, 7 pillows, 2 quotients of growing subsets of the
  // secondary set (Fig. 9e-h), after extraction, blocks, refined as placed, refined.
  int stages = 0;
  for (auto& e : fs::directory_iterator(out / "steps")) stages += e.path().extension() == ".vtk";
  EXPECT_EQ(stages, 1 + 1 + 7 + 2 + 1 + 1 + 1 + 1);
  EXPECT_TRUE(fs::exists(out / "steps" / "06_placed.vtk"));
  ASSERT_EQ(j["extraction"]["subsets"].size(), 2u);
  for (const auto& s : j["extraction"]["subsets"]) {
    EXPECT_TRUE(fs::exists(out / "steps" / (s["stage"].get<std::string>() + ".vtk"))) << s.dump();
    EXPECT_LT(s["sheets"].get<int>(), j["extraction"]["extracted"].get<int>());
    EXPECT_EQ(s["valid"].get<bool>(), s["defect"].get<std::string>().empty()) << s.dump();
  }
  std::string thex = slurp(out / "steps" / "02_thex.vtk");
  EXPECT_NE(thex.find("sheet0"), std::string::npos);
  EXPECT_NE(thex.find("level0"), std::string::npos);
  // The last pillow stage is the fundamental mesh (Fig. 16a). Its fields: level_g is the
  // bit mask of check --vtk; fun_sheet_g the insertion index of the fun sheet (report's
  // fun_sheets.inserted). Inserted sheets 3 and 4 are cut 0 pillowed from both sides (the
  // two level 3 sheets along one Type 2 cycle, Fig. 16b): each is a non-empty set of hexes
  // whose sheet has the level 3 bit; sheets that are no fun sheet have mask 0.
  funsheet::io::Fields f;
  funsheet::HexMesh fm = funsheet::io::read_hex_mesh((out / "steps" / "03_pillow_07.vtk").string(), nullptr, &f);
  EXPECT_EQ(fm.num_hexes(), j["fundamental_mesh"]["hexes"].get<int>());
  auto field = [&](const std::string& n) -> const std::vector<double>& {
    for (auto& x : f.cell)
      if (x.name == n) return x.values;
    ADD_FAILURE() << "no cell field " << n;
    static std::vector<double> none;
    return none;
  };
  ASSERT_EQ(j["fun_sheets"]["inserted"][3]["cuts"][0]["cut"], 0);
  ASSERT_EQ(j["fun_sheets"]["inserted"][4]["cuts"][0]["cut"], 0);
  std::map<int, int> hexes_of_fun;
  for (int g = 0; g < 3; ++g) {
    const auto& fun = field("fun_sheet" + std::to_string(g));
    const auto& lev = field("level" + std::to_string(g));
    ASSERT_EQ(fun.size(), static_cast<size_t>(fm.num_hexes()));
    for (size_t h = 0; h < fun.size(); ++h) {
      int k = static_cast<int>(fun[h]), mask = static_cast<int>(lev[h]);
      if (k < 0) continue;
      ++hexes_of_fun[k];
      int level = j["fun_sheets"]["inserted"][k]["level"].get<int>();
      EXPECT_TRUE(mask & (1 << (level - 1))) << "hex " << h << " group " << g << " fun sheet " << k;
    }
  }
  EXPECT_EQ(hexes_of_fun.size(), 7u);  // every inserted fun sheet is a sheet of this mesh
  EXPECT_GT(hexes_of_fun[3], 0);
  EXPECT_GT(hexes_of_fun[4], 0);
  // The stage files carry their face labels: `extract --secondary` on the fundamental mesh
  // (every sheet that is not a fun sheet of the checker, at once) gives the house's blocks.
  CmdResult x = run_funsheet("extract " + (out / "steps" / "03_pillow_07.vtk").string() + " --secondary -o " +
                             (out / "q.vtk").string() + " --json");
  ASSERT_EQ(x.code, 0) << x.err;
  nlohmann::json xj = nlohmann::json::parse(x.out);
  EXPECT_EQ(xj["labels"], "face_labels");
  EXPECT_EQ(xj["hexes_after"], 24);
  EXPECT_EQ(funsheet::io::read_hex_mesh((out / "q.vtk").string()).num_nodes(), 51);
  fs::remove_all(out);
}

TEST(GenerateCli, ProgressLinesAndOtherFormats) {
  fs::path out = scratch("cube");
  CmdResult r = run_funsheet("generate " + corpus("cube.off") + " -o " + out.string() + " --refine 1 --format msh");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"step 1", "step 2", "step 3", "step 4", "step 5", "step 6"})
    EXPECT_NE(r.err.find(s), std::string::npos) << s;
  EXPECT_EQ(funsheet::io::read_hex_mesh((out / "blocks.msh").string()).num_hexes(), 8);
  EXPECT_EQ(funsheet::io::read_hex_mesh((out / "mesh.msh").string()).num_hexes(), 8);
  fs::remove_all(out);
}

TEST(GenerateCli, BadInputIsOneLineAndNoOutput) {
  fs::path out = scratch("bad");
  fs::path bad = scratch("truncated.off");
  {
    std::ofstream f(bad);
    f << "OFF\n8 6 0\n0 0 0\n1 0 0\n";
  }
  for (const std::string& args :
       {"generate /nonexistent/model.off -o " + out.string(),
        "generate " + bad.string() + " -o " + out.string(),
        "generate " + corpus("cube.off") + " -o " + out.string() + " --format xyz",
        "generate " + corpus("cube.off") + " -o " + out.string() + " --refine 0",
        "generate " + corpus("cube.off") + " -o " + out.string() + " --solver magic",
        "generate " + corpus("cube.off") + " -o " + out.string() + " --max-volume -3",
        "generate " + corpus("cube.off") + " -o " + out.string() + " --objective angles",  // the greedy has none
        "generate " + corpus("cube.off") + " -o " + out.string() + " --solver exact --objective magic",
        // the apex (valence 5) is outside the paper table: no assignment under it
        "generate " + corpus("pentagonal_pyramid.off") + " -o " + out.string() + " --rules paper --quiet"}) {
    CmdResult r = run_funsheet(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  fs::remove(bad);
}

// ---- Issue 13: the default classification chain, and tags in the outputs ----

namespace {
/// The (solver/rules, outcome) of each link report.json lists.
std::vector<std::string> chain_of(const nlohmann::json& j) {
  std::vector<std::string> v;
  for (const auto& a : j["classification_chain"])
    v.push_back(a["solver"].get<std::string>() + "/" + a["rules"].get<std::string>() + ":" +
                a["outcome"].get<std::string>());
  return v;
}
}  // namespace

TEST(GenerateChain, NoFlagBuildsTheNotchAndSaysWhichClassificationItUsed) {
  // The paper's greedy loops on the notch, the exact solver finds no plan under the paper's
  // table: the default chain goes on to the exact solver under the derived table.
  fs::path out = scratch("notch_default");
  CmdResult r = run_funsheet("generate " + corpus("notch.off") + " -o " + out.string() + " --refine 1");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["classification_choice"], "default chain");
  EXPECT_EQ(chain_of(j), (std::vector<std::string>{"greedy/paper:no_plan", "exact/paper:no_plan", "exact/derived:used"}));
  EXPECT_NE(j["classification_chain"][0]["reason"].get<std::string>().find("greedy loops"), std::string::npos);
  EXPECT_EQ(j["solver_used"], "exact");
  EXPECT_EQ(j["rule_used"], "derived");
  EXPECT_EQ(j["classification"]["rules"], "derived");
  // The progress lines say it too.
  EXPECT_NE(r.err.find("greedy/paper gives no plan"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("classification exact/derived (default chain)"), std::string::npos) << r.err;
  fs::remove_all(out);
}

TEST(GenerateChain, NoFlagBuildsHouseCornerWithTheThirdLink) {
  // The paper's table has no buildable assignment (corpus/README.md, house_corner.off): the
  // exact solver says so at classification, and the derived table's buildable optimum builds.
  fs::path out = scratch("house_corner_default");
  CmdResult r = run_funsheet("generate " + corpus("house_corner.off") + " -o " + out.string() + " --refine 1 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(chain_of(j), (std::vector<std::string>{"greedy/paper:no_plan", "exact/paper:no_plan", "exact/derived:used"}));
  EXPECT_NE(j["classification_chain"][1]["reason"].get<std::string>().find("no buildable assignment"), std::string::npos)
      << j["classification_chain"][1]["reason"];
  EXPECT_EQ(j["rule_used"], "derived");
  fs::remove_all(out);
}

TEST(GenerateChain, ExplicitOptionsKeepTheirMeaning) {
  // --rules paper alone is the paper's greedy with the paper's table, which loops on the
  // notch: it fails as it always did, no chain.
  fs::path out = scratch("notch_paper");
  CmdResult r = run_funsheet("generate " + corpus("notch.off") + " -o " + out.string() + " --rules paper --quiet");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("greedy loops"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("chain"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // --rules derived alone: the greedy with the derived table.
  r = run_funsheet("generate " + corpus("notch.off") + " -o " + out.string() + " --rules derived --refine 1 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["classification_choice"], "explicit");
  EXPECT_EQ(chain_of(j), (std::vector<std::string>{"greedy/derived:used"}));
  EXPECT_EQ(j["solver_used"], "greedy");
  fs::remove_all(out);
  // --objective reaches the exact solver: the report's classification says which it minimized.
  r = run_funsheet("generate " + corpus("notch.off") + " -o " + out.string() +
                   " --solver exact --rules derived --objective angles --refine 1 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["classification"]["objective"], "angles");
  fs::remove_all(out);
}

TEST(GenerateChain, ClassifyUsesTheSameChain) {
  CmdResult r = run_funsheet("classify " + corpus("notch.off") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(chain_of(j), (std::vector<std::string>{"greedy/paper:no_plan", "exact/paper:no_plan", "exact/derived:used"}));
  EXPECT_EQ(j["rule_used"], "derived");
  r = run_funsheet("classify " + corpus("notch.off"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("classification: exact/derived (default chain; greedy/paper: ", 0), 0u) << r.out;
  // No link gives a plan: one failure, exit 1, the paper's classification shown. A pyramid
  // over a nonagon: its 9-valent apex is in neither table (kMaxDerivedValence = 8).
  fs::path hex = scratch("nonagonal_pyramid.off");
  {
    std::ofstream f(hex);
    f << "OFF\n10 10 0\n";
    for (int k = 0; k < 9; ++k) f << std::cos(k * M_PI * 2 / 9) << " " << std::sin(k * M_PI * 2 / 9) << " 0\n";
    f << "0 0 1\n9 8 7 6 5 4 3 2 1 0\n";
    for (int k = 0; k < 9; ++k) f << "3 " << k << " " << (k + 1) % 9 << " 9\n";
  }
  r = run_funsheet("classify " + hex.string() + " --json");
  EXPECT_EQ(r.code, 1) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["classification_chain"].size(), 4u);
  EXPECT_EQ(j["rule_used"], "paper");
  fs::remove(hex);
}

TEST(GenerateTags, EveryFormatCarriesTheBoundaryQuadsAndBlocks) {
  for (const char* fmt : {"vtk", "msh", "mesh", "exo"}) {
    SCOPED_TRACE(fmt);
    fs::path out = scratch(std::string("house_tags_") + fmt);
    CmdResult r = run_funsheet("generate " + corpus("house.off") + " -o " + out.string() + " --refine 2 --quiet --format " + fmt);
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* stem : {"blocks", "mesh"}) {
      funsheet::io::MeshTags tags;
      funsheet::io::Warnings w;
      const std::string path = (out / (std::string(stem) + "." + fmt)).string();
      funsheet::HexMesh m = funsheet::io::read_hex_mesh(path, &w, nullptr, &tags);
      EXPECT_TRUE(w.empty()) << w.front();
      const bool blocks = std::string(stem) == "blocks";
      ASSERT_EQ(m.num_hexes(), blocks ? 24 : 24 * 8);
      // Every boundary face is a tagged quad; the house has 9 surfaces.
      std::map<std::array<funsheet::Index, 4>, int> faces;
      for (const auto& h : m.hexes)
        for (const auto& f : std::array<std::array<int, 4>, 6>{{{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}}) {
          std::array<funsheet::Index, 4> k{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
          std::sort(k.begin(), k.end());
          ++faces[k];
        }
      size_t boundary = 0;
      for (auto& [k, n] : faces) boundary += n == 1;
      EXPECT_EQ(tags.quads.size(), boundary);
      std::set<int> surfaces;
      for (const auto& q : tags.quads) surfaces.insert(q.surface);
      EXPECT_EQ(surfaces, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
      ASSERT_EQ(tags.block.size(), static_cast<size_t>(m.num_hexes()));
      for (size_t h = 0; h < tags.block.size(); ++h)
        EXPECT_EQ(tags.block[h], blocks ? static_cast<int>(h) : static_cast<int>(h / 8)) << h;
    }
    fs::remove_all(out);
  }
}

// `funsheet generate STEP -o OUT ARGS --quiet`: its report; empty (and a failure) when the
// run does not exit 0.
static nlohmann::json generate_report(const std::string& step, const fs::path& out, const std::string& args) {
  const CmdResult r = run_funsheet("generate " + step + " -o " + out.string() + " " + args + " --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
  return r.code == 0 ? nlohmann::json::parse(slurp(out / "report.json")) : nlohmann::json{};
}

// A generate report with status ok, `blocks` blocks, and a refined mesh with no inverted hex
// whose minimum scaled Jacobian is at least `min_sj`.
static void expect_ok_refined(const nlohmann::json& j, int blocks, double min_sj) {
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["blocks"], blocks);
  EXPECT_EQ(j["refined"]["inverted"], 0);
  EXPECT_GE(j["refined"]["min_scaled_jacobian"].get<double>(), min_sj);
}

// `funsheet check MESH --model STEP` finds the mesh fundamental on the CAD.
static void expect_fundamental_on(const fs::path& mesh, const std::string& step) {
  SCOPED_TRACE(mesh.filename().string());
  const CmdResult r = run_funsheet("check " + mesh.string() + " --model " + step + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json c = nlohmann::json::parse(r.out);
  EXPECT_TRUE(c["fundamental"].get<bool>()) << c["violations"].dump();
}

// The corpus' CAD parts (corpus/cad, docs/models.md "CAD parts"): generate from STEP gives the
// planned block counts with status ok, and `funsheet check` finds the blocks and the refined
// mesh fundamental with respect to the CAD itself (Def. 8 on the exact surfaces: block faces
// are chords of the curved ones, fundamental/association.cpp).
// Issue 12's bar for the CAD parts, with the default options: status ok, no inverted hex,
// refined min scaled Jacobian >= 0.3, Hausdorff distance to the CAD below 1e-3 of the
// bounding-box diagonal (the refined mesh's nodes span the part's box).
TEST(GenerateCad, CorpusPartsGiveTheirBlocksFundamentalWithRespectToTheCad) {
  struct Part {
    const char* name;
    int blocks;
  };
  for (const Part& p : {Part{"cylinder", 10}, Part{"plate_hole", 24}, Part{"l_bracket", 39}, Part{"filleted_box", 6},
                        Part{"rounded_box", 10}, Part{"blind_hole", 58}, Part{"hole_near_side", 24}, Part{"arch", 16},
                        // the blind hole's tube leaving through a curved bottom, two bottom
                        // planes, and a bottom and a groove's ceiling (ruled_extension.cpp; the
                        // groove's Hausdorff distance was 1.1e-3 of the diagonal over three
                        // rounds while its floor's rim was measured on the facets' chords)
                        Part{"blind_hole_curved_bottom", 58}, Part{"blind_hole_vee_bottom", 65},
                        Part{"blind_hole_over_groove", 176},
                        // the tube entering the solid again below a tunnel (179: measured)
                        Part{"blind_hole_over_tunnel", 179},
                        // a half-cylindrical boss against a side, with the plane normal to its
                        // foot at its middle (23: measured; inverted blocks before the plane)
                        Part{"half_boss_against_wall", 23}}) {
    SCOPED_TRACE(p.name);
    const std::string step = corpus(std::string("cad/") + p.name + ".step");
    fs::path out = scratch(std::string("cad_") + p.name);
    CmdResult r = run_funsheet("generate " + step + " -o " + out.string() + " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["blocks"], p.blocks);
    EXPECT_EQ(j["refined"]["inverted"], 0);
    // Valid by construction: as placed on the model, before its smoothing (step 6 spreads
    // opposite block edges alike; the blind hole over a tunnel folded 11 hexes before).
    EXPECT_EQ(j["refined"]["placed"]["inverted"], 0);
    EXPECT_GE(j["refined"]["min_scaled_jacobian"].get<double>(), 0.3);
    const funsheet::HexMesh m = funsheet::io::read_hex_mesh((out / "mesh.vtk").string());
    funsheet::Vec3 lo = m.nodes[0], hi = m.nodes[0];
    for (const auto& q : m.nodes) {
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    EXPECT_LT(j["refined"]["hausdorff"].get<double>(), 1e-3 * funsheet::norm(hi - lo));
    for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
    fs::remove_all(out);
  }
}

// The boss on a half cylinder (corpus/cad/boss_on_half_cylinder.geo, its fun sheets derived
// there by hand: 4 / 2 / 2 and 2 planned). It was refused at classification, every link alike
// ("extension leaves the solid through the curved surface"): the curved top's rulings under the
// boss crossed. Its top is now continued as the disc on its own cylinder; the blocks (38, as
// measured) and the refined mesh must be valid and fundamental on the STEP file.
// corpus/cad/boss_off_crest.geo and boss_wide.geo, found by the boss property, are the same part
// off the crest and with a wide boss.
TEST(GenerateCad, BossOnAHalfCylinderGivesFundamentalBlocks) {
  for (const char* part : {"boss_on_half_cylinder", "boss_off_crest", "boss_wide"}) {
    SCOPED_TRACE(part);
    const std::string step = corpus(std::string("cad/") + part + ".step");
    fs::path out = scratch(std::string("cad_") + part);
    CmdResult r = run_funsheet("generate " + step + " -o " + out.string() + " --quiet --refine 2 --hausdorff-tolerance 0");
    ASSERT_EQ(r.code, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["fun_sheets"]["level1"], 4);
    EXPECT_EQ(j["fun_sheets"]["level2"], 2);
    EXPECT_EQ(j["fun_sheets"]["level3"], 2);
    EXPECT_EQ(j["fun_sheets"]["planned"], 2);
    EXPECT_EQ(j["blocks"], 38);
    EXPECT_EQ(j["block_mesh"]["inverted"], 0);
    EXPECT_EQ(j["refined"]["inverted"], 0);
    for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
    fs::remove_all(out);
  }
}

// The curved wall on a floor (corpus/cad/curved_wall.geo, its blocks derived there by hand):
// with the derived table its open concave arc is Type 3 and the wall's cylinder continues
// below it as an open strip (it was refused: "its extension is built along a closed curve
// only"): 6/2/2 fun sheets, 24 blocks. The default chain's first link, the paper's table,
// makes the arc Type 2 instead: 18 blocks. Both ok and fundamental on the STEP file.
TEST(GenerateCad, CurvedWallAtAnOpenArcGivesFundamentalBlocksWithEitherTable) {
  const std::string step = corpus("cad/curved_wall.step");
  struct Run {
    const char* flags;
    int l1, l2, l3, blocks;
  };
  for (const Run& run : {Run{"--solver exact --rules derived", 6, 2, 2, 24}, Run{"", 7, 0, 2, 18}}) {
    SCOPED_TRACE(run.flags);
    fs::path out = scratch("cad_curved_wall");
    CmdResult r = run_funsheet("generate " + step + " -o " + out.string() + " --quiet " + run.flags);
    ASSERT_EQ(r.code, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["fun_sheets"]["level1"], run.l1);
    EXPECT_EQ(j["fun_sheets"]["level2"], run.l2);
    EXPECT_EQ(j["fun_sheets"]["level3"], run.l3);
    EXPECT_EQ(j["blocks"], run.blocks);
    EXPECT_EQ(j["block_mesh"]["inverted"], 0);
    EXPECT_EQ(j["refined"]["inverted"], 0);
    for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
    fs::remove_all(out);
  }
}

// A sphere (corpus/cad/sphere.geo): no curve, one surface of genus 0. The three planes planned
// through its centre give the cube-sphere (7 blocks, derived in the .geo), valid and
// fundamental on the STEP file, within seconds.
TEST(GenerateCad, SphereGivesTheCubeSpheresSevenBlocks) {
  const std::string step = corpus("cad/sphere.step");
  fs::path out = scratch("cad_sphere");
  CmdResult r = run_funsheet("generate " + step + " -o " + out.string() + " --quiet --refine 2 --hausdorff-tolerance 0");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["fun_sheets"]["level1"], 1);
  EXPECT_EQ(j["fun_sheets"]["planned"], 3);
  EXPECT_EQ(j["blocks"], 7);
  EXPECT_EQ(j["block_mesh"]["inverted"], 0);
  EXPECT_EQ(j["refined"]["inverted"], 0);
  for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
  fs::remove_all(out);
}

// A torus (corpus/cad/torus.geo: one surface, genus 1, no curve): its fun sheet alone gives no
// hex, and no sheets are planned for a genus above 0 (three centre planes, the sphere's, leave
// blocks that glue boundary faces: step 5 would keep a thousand THex sheets). It is refused at
// classification, in one line naming the surface and the reason, with no output.
TEST(GenerateCad, TorusWithoutCurvesIsRefusedInOneLine) {
  fs::path out = scratch("cad_torus");
  CmdResult r = run_funsheet("generate " + corpus("cad/torus.step") + " -o " + out.string() + " --quiet");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("surface 0 (genus 1) has no curve"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// The default chain judges a link by its blocks (docs/classification-default.md): the arch's
// first link (greedy/paper) gives valid, fundamental blocks, so it is used, and step 6
// refines once, whatever the refined mesh's quality: a link is not passed over, and its blocks
// refined again by the next, for what step 6 made of them. Should the refined mesh not be ok
// (a block face spans over 90 degrees of the tunnel), report.json's status_reason names step 6.
TEST(GenerateChain, Step6RefinesOnceTheLinkWhoseBlocksAreOk) {
  const std::string step = corpus("cad/arch.step");
  fs::path out = scratch("cad_arch");
  CmdResult r = run_funsheet("generate " + step + " -o " + out.string());
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.err;
  auto count = [&](const std::string& what) {
    int n = 0;
    for (size_t at = r.err.find(what); at != std::string::npos; at = r.err.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("step 6: round 1:"), 1) << r.err;
  EXPECT_EQ(count("step 6: refined"), 1) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["classification_chain"].size(), 1u);
  EXPECT_EQ(j["classification_chain"][0]["outcome"], "used");
  EXPECT_TRUE(j["block_mesh"]["fundamental"].get<bool>());  // what the chain judged it by
  EXPECT_EQ(j["block_mesh"]["inverted"], 0);
  if (j["status"] != "ok") {  // the status says which step made it so
    EXPECT_EQ(j["status"], "inverted");
    EXPECT_EQ(j["status_reason"].get<std::string>().rfind("step 6: ", 0), 0u) << j["status_reason"];
    EXPECT_NE(r.err.find("step 6: the blocks are valid"), std::string::npos) << r.err;
  } else {
    EXPECT_EQ(j["status_reason"], "");
  }
  fs::remove_all(out);
}

// The slot (corpus/cad/slot.geo, its 80 blocks derived there by hand). Its rims had no axial
// planes, and step 5 kept 349 secondary sheets. With two planes through the centroid of its
// rims, it was the blind hole's 58 blocks, and a long slot's blocks at a round end could fold
// (model/brep_build.cpp, stadium). With the plane along it and one across each round end's
// centre: ok, 80 blocks, the blocks and the refined mesh fundamental on the STEP file. (The
// block smoothing keeps each block face within 0.2 of its diagonal of its surface,
// SmoothOptions::face_fit: it slid corners along a round end until one face spanned it.)
TEST(GenerateCad, SlotWithRoundEndsGetsAPlaneAcrossEachEnd) {
  const std::string step = corpus("cad/slot.step");
  fs::path out = scratch("cad_slot");
  const nlohmann::json j = generate_report(step, out, "--refine 2 --hausdorff-tolerance 0");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["fun_sheets"]["planned"], 3);
  EXPECT_EQ(j["blocks"], 80);
  EXPECT_EQ(j["refined"]["inverted"], 0);
  for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
  fs::remove_all(out);
}

// A loop of fillets round a box's top (corpus/cad/top_filleted_box.geo): its sides, fillets
// and top were one surface with creases inside (the sides' vertical edges), its 6 blocks valid
// but 1,731 of 98,124 refined hexes inverted after 6.5 minutes. As 10 surfaces (ModelCad.
// FacesJoinedTangentially...): ok, the blocks and the refined mesh fundamental on the STEP
// file, valid as placed. (16 blocks: measured. Refined min 0.08: the greedy makes the top's
// corners V3A, with the tangent lines Type 1, and there the fillets' mitre leaves the corner
// along the top's plane, so a block corner's three edges there are nearly coplanar.)
TEST(GenerateCad, AFilletLoopRoundTheTopGivesValidFundamentalBlocks) {
  const std::string step = corpus("cad/top_filleted_box.step");
  fs::path out = scratch("cad_top_filleted_box");
  const nlohmann::json j = generate_report(step, out, "");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["blocks"], 16);
  EXPECT_EQ(j["refined"]["inverted"], 0);
  EXPECT_EQ(j["refined"]["placed"]["inverted"], 0);
  for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
  fs::remove_all(out);
}

// The rounded pocket (corpus/cad/rounded_pocket.geo: the blind hole's 58 blocks, derived
// there). Step 5 merges the rim's nodes between two axial planes into one block node; their
// mean lay on a long side, beside a corner, so one block edge rounded two corners (180
// degrees) and its wall faces were skewed (refined min scaled Jacobian 0.05, 68,768 hexes,
// 97 s). Placed where half of the run's turning is reached (ops/bends.hpp, BendPlacement),
// each rim's 4 block nodes sit at the corners' middles, derived in the .geo, and the block
// smoothing keeps each on its corner's arc (BendGuard::allows): within 1e-3 of the circle of
// radius 0.5 round the corner's centre, and more than 0.05 past the centre along both axes
// (off the straight sides, where the arc's ends are). Each wall face's rim edge then gathers
// its nodes on the two corners' arcs, and the block edge opposite it is spread alike
// (ops/refine.hpp, place_on_model): spread by its length, the ring of blocks folded 11 refined
// hexes as placed and the smoothed mesh's minimum was 0.35; now none, and at least 0.6.
TEST(GenerateCad, RoundedPocketHasItsRimNodesInItsCorners) {
  const std::string step = corpus("cad/rounded_pocket.step");
  fs::path out = scratch("cad_rounded_pocket");
  const nlohmann::json j = generate_report(step, out, "");
  ASSERT_FALSE(j.empty());
  expect_ok_refined(j, 58, 0.6);
  EXPECT_EQ(j["refined"]["placed"]["inverted"], 0);
  const funsheet::HexMesh b = funsheet::io::read_hex_mesh((out / "blocks.vtk").string());
  std::set<funsheet::Index> used;
  for (const funsheet::Hex& h : b.hexes) used.insert(h.begin(), h.end());
  for (double z : {2.0, 4.0}) {
    std::vector<funsheet::Vec3> rim;  // the block nodes on this rim
    for (funsheet::Index n : used) {
      const funsheet::Vec3& p = b.nodes[n];
      // Distance to the rounded rectangle x in [2, 8], y in [2, 6], corner radius 0.5.
      const double qx = std::abs(p[0] - 5) - 2.5, qy = std::abs(p[1] - 4) - 1.5;
      const double d = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - 0.5;
      if (std::abs(p[2] - z) < 1e-6 && std::abs(d) < 1e-3) rim.push_back(p);
    }
    EXPECT_EQ(rim.size(), 4u) << "the rim at z = " << z;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const double cx = 5 + 2.5 * sx, cy = 4 + 1.5 * sy;  // the corner's centre
        const auto on_arc = std::count_if(rim.begin(), rim.end(), [&](const funsheet::Vec3& p) {
          return (p[0] - cx) * sx > 0.05 && (p[1] - cy) * sy > 0.05;
        });
        EXPECT_EQ(on_arc, 1) << "the corner at (" << cx << ", " << cy << "), z = " << z;
      }
  }
  for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
  fs::remove_all(out);
}

// A deep blind hole whose placement folds however its edges are spread, with 4 circle sectors
// (corpus/cad/blind_hole_deep_folding.geo: 54 inverted hexes as placed). Every placement tried
// is smoothed and the best kept; of the first two (full turning share; the folded blocks'
// edges graded and straightened) the better ended at min scaled Jacobian 0.21, below issue
// 20's bar of 0.3, and the one with every edge graded at 0.86.
TEST(GenerateCad, ADeepBlindHoleWhosePlacementFoldsKeepsTheBestSmoothedPlacement) {
  const std::string step = corpus("cad/blind_hole_deep_folding.step");
  fs::path out = scratch("cad_blind_hole_deep_folding");
  const nlohmann::json j = generate_report(step, out, "--circle-sectors 4");
  ASSERT_FALSE(j.empty());
  expect_ok_refined(j, 58, 0.6);
  EXPECT_TRUE(j["refined"]["hausdorff_within_tolerance"].get<bool>());
  fs::remove_all(out);
}

// The same deep blind hole with --circle-sectors 8: four planes through the hole's axis, 45
// degrees apart, instead of two, so that every block face along the hole turns 45 degrees
// (sagitta 8 % of the radius, not 29 %). Its refined mesh is then valid as placed, before any
// smoothing, and fundamental on the STEP file. With 4 sectors (the test above, which does not
// assert it) 54 hexes were measured folded as placed; 108 blocks were measured with 8 (58 with
// 4), a count not derived here and so not asserted.
TEST(GenerateCad, EightCircleSectorsMakeTheDeepBlindHoleValidAsPlaced) {
  const std::string step = corpus("cad/blind_hole_deep_folding.step");
  fs::path out = scratch("cad_blind_hole_deep_folding_8");
  const nlohmann::json j = generate_report(step, out, "--circle-sectors 8");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "ok");
  std::vector<funsheet::Vec3> axial;
  for (const auto& c : j["classification"]["cuts"])
    if (c["kind"] == "axial") axial.push_back({c["normal"][0], c["normal"][1], c["normal"][2]});
  ASSERT_EQ(axial.size(), 4u);
  std::vector<double> angles;  // between the planes' normals, folded into [0, 90]
  for (std::size_t a = 0; a < axial.size(); ++a)
    for (std::size_t b = a + 1; b < axial.size(); ++b)
      angles.push_back(std::acos(std::min(1.0, std::abs(funsheet::dot(axial[a], axial[b])))) * 180 / std::numbers::pi);
  std::sort(angles.begin(), angles.end());  // four pairs 45 degrees apart, two 90
  for (std::size_t k = 0; k < angles.size(); ++k) EXPECT_NEAR(angles[k], k < 4 ? 45 : 90, 1e-6) << k;
  EXPECT_EQ(j["refined"]["placed"]["inverted"], 0);
  EXPECT_GE(j["refined"]["placed"]["min_scaled_jacobian"].get<double>(), 0.5);
  EXPECT_EQ(j["refined"]["inverted"], 0);
  EXPECT_GE(j["refined"]["min_scaled_jacobian"].get<double>(), 0.8);
  for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
  fs::remove_all(out);
}

// The same deep blind hole with the default --circle-sectors auto: the run with 4 sectors folds
// refined hexes as placed in the blocks along the hole's wall, so the part is generated again
// with 8 sectors at the hole's circles (the axis' two bisecting planes added), and that run,
// valid as placed, is kept. The first run's folds are this part's (the test above), asserted
// here as the trigger.
TEST(GenerateCad, AutoCircleSectorsSplitTheBlocksAlongAHoleWhoseRefinedMeshFolds) {
  const std::string step = corpus("cad/blind_hole_deep_folding.step");
  fs::path out = scratch("cad_blind_hole_deep_folding_auto");
  const nlohmann::json j = generate_report(step, out, "");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["circle_sectors_choice"], "auto");
  const nlohmann::json& tried = j["circle_sectors_tried"];
  ASSERT_EQ(tried.size(), 2u);
  EXPECT_TRUE(tried[0]["eight_sector_circles"].empty());
  EXPECT_GT(tried[0]["placed_inverted"].get<int>(), 0);
  EXPECT_EQ(tried[1]["status"], "ok");
  EXPECT_EQ(tried[1]["placed_inverted"], 0);
  EXPECT_FALSE(j["eight_sector_circles"].empty());  // the second run, kept
  EXPECT_EQ(j["eight_sector_circles"], tried[1]["eight_sector_circles"]);
  int axial = 0;
  for (const auto& c : j["classification"]["cuts"]) axial += c["kind"] == "axial";
  EXPECT_EQ(axial, 4);
  EXPECT_EQ(j["refined"]["placed"]["inverted"], 0);
  EXPECT_EQ(j["refined"]["inverted"], 0);
  EXPECT_GE(j["refined"]["min_scaled_jacobian"].get<double>(), 0.8);
  for (const char* mesh : {"blocks.vtk", "mesh.vtk"}) expect_fundamental_on(out / mesh, step);
  // A part that does not fold is run once (plate_hole: valid as placed with 4).
  const std::string plate = corpus("cad/plate_hole.step");
  const nlohmann::json p = generate_report(plate, out, "");
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p["circle_sectors_tried"].size(), 1u);
  EXPECT_EQ(p["circle_sectors"], 4);
  EXPECT_TRUE(p["eight_sector_circles"].empty());
  // An explicit count is kept whatever the folds.
  const nlohmann::json e = generate_report(step, out, "--circle-sectors 4 --refine 2");
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e["circle_sectors_choice"], "explicit");
  EXPECT_EQ(e["circle_sectors_tried"].size(), 1u);
  fs::remove_all(out);
}

// The boss near a half cylinder's end (corpus/cad/boss_near_end.geo, found by the boss
// property): its 38 blocks are fundamental at step 5, and the block smoothing squeezed a
// block face of the curved top to 0.003 wide along the end's semicircle, so that the check
// associated it with the end face (Def. 8) and the blocks were not fundamental on the STEP.
// The smoothing now keeps surface nodes off their surface's curves.
TEST(GenerateCad, BossNearAHalfCylindersEndKeepsItsBlocksOnTheModel) {
  const std::string step = corpus("cad/boss_near_end.step");
  fs::path out = scratch("cad_boss_near_end");
  const nlohmann::json j = generate_report(step, out, "--refine 1");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["blocks"], 38);
  expect_fundamental_on(out / "blocks.vtk", step);
  fs::remove_all(out);
}

// The off-centre hole (corpus/cad/off_centre_hole.geo): its axial cut crossed the triangles of
// the hole's wall in a zigzag and two PLC points coincided ("the PLC for TetGen is invalid"),
// whatever the classification; with the axial planes imprinted on the faces the cut runs along
// the facets' edges, and the part gives the plate's 24 blocks, fundamental on the CAD.
TEST(GenerateCad, OffCentreHoleIsCutAlongTheFacetsOfItsWall) {
  const std::string step = corpus("cad/off_centre_hole.step");
  fs::path out = scratch("cad_off_centre_hole");
  CmdResult r = run_funsheet("generate " + step + " -o " + out.string() + " --refine 1 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["blocks"], 24);
  EXPECT_EQ(j["plc"]["intersection_points"], 0);  // the cuts end on model points only
  r = run_funsheet("check " + (out / "blocks.vtk").string() + " --model " + step + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["fundamental"].get<bool>());
  fs::remove_all(out);
}

// Issue 20: "the refined mesh is then valid by construction, not untangled afterwards". The
// report says how the refined mesh was as step 6 placed it on the model, before its smoothing
// (refined.placed), and --steps writes it (06_placed.vtk): read back by `funsheet quality`, the
// file has the reported quality, and the smoothing after it never lowers the minimum. Placed
// with every block edge beside a curved wall bent along it, the off-centre hole (r 0.66, 0.27
// from the side x = 0) had 3 inverted hexes, in the block above the layer over the hole, whose
// corner the bent edge left at 37 degrees; the slot had 167, under its floor at the corners of
// its bounding rectangle. Step 6 now keeps straight the bent edges of the blocks that fold and
// places them again: both are valid as placed.
TEST(GenerateCad, TheRefinedMeshAsPlacedIsValidReportedAndWritten) {
  for (const char* part : {"off_centre_hole", "slot"}) {
    SCOPED_TRACE(part);
    const std::string step = corpus(std::string("cad/") + part + ".step");
    fs::path out = scratch(std::string("cad_placed_") + part);
    const nlohmann::json j = generate_report(step, out, "--steps");
    ASSERT_FALSE(j.empty());
    const nlohmann::json& placed = j["refined"]["placed"];
    ASSERT_TRUE(placed.contains("min_scaled_jacobian")) << j["refined"].dump();
    const CmdResult r = run_funsheet("quality " + (out / "steps" / "06_placed.vtk").string() + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json q = nlohmann::json::parse(r.out);
    EXPECT_EQ(q["hexes"], j["refined"]["hexes"]);
    EXPECT_NEAR(q["min_scaled_jacobian"].get<double>(), placed["min_scaled_jacobian"].get<double>(), 1e-9);
    EXPECT_EQ(q["inverted"], placed["inverted"]);
    EXPECT_EQ(placed["inverted"], 0);
    EXPECT_GT(placed["min_scaled_jacobian"].get<double>(), 0);
    EXPECT_GE(j["refined"]["min_scaled_jacobian"].get<double>(), placed["min_scaled_jacobian"].get<double>());
    EXPECT_EQ(j["status"], "ok");
    fs::remove_all(out);
  }
}

// Blind holes the blind-hole property found refused, whatever the classification (kept in
// corpus/cad with their stories): blind_hole_shallow, whose floor plane passes within rounding
// of facet corners of the box's sides (its extension had triangles with two corners 1e-15
// apart: "cut 1: fewer than 3 distinct corners"), and blind_hole_off_grid, whose axial planes
// are not at doubles (the wall's extension crossed an axial cut in a sliver: "cut triangle ...
// lies outside the model"), and blind_hole_flat_tets, where TetGen without a quality bound
// returned a flat tet ("both hexes at a quad of cut 2 lie on one side of it"; step 2 now runs
// it again with -q2); and blind_hole_exit_on_axial_plane (scripts/measure-holes), whose
// extension ended an ulp off an axial plane through points that are not doubles. Each gives
// the blind hole's 58 blocks with 4 circle sectors (blind_hole_flat_tets folds as placed so,
// and --circle-sectors auto would take 8 there), fundamental on its CAD.
TEST(GenerateCad, BlindHolesThePropertyFoundGiveTheirBlocks) {
  for (const char* name :
       {"blind_hole_shallow", "blind_hole_off_grid", "blind_hole_flat_tets", "blind_hole_exit_on_axial_plane"}) {
    SCOPED_TRACE(name);
    const std::string step = corpus(std::string("cad/") + name + ".step");
    fs::path out = scratch(std::string("cad_") + name);
    CmdResult r = run_funsheet("generate " + step + " -o " + out.string() + " --refine 1 --circle-sectors 4 --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["blocks"], 58);
    r = run_funsheet("check " + (out / "blocks.vtk").string() + " --model " + step + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["fundamental"].get<bool>());
    fs::remove_all(out);
  }
}
