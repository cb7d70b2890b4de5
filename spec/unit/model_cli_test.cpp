// funsheet model MODEL [--json]: the BRep as text and JSON; bad models exit 2 with one
// error line on stderr naming the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run(const std::string& args) {
  fs::path dir = fs::temp_directory_path() / ("funsheet_model_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path out = dir / "out.txt", err = dir / "err.txt";
  std::string cmd = std::string(FUNSHEET_BIN) + " " + args + " >" + out.string() + " 2>" + err.string();
  int status = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

const std::string kCorpus = std::string(FUNSHEET_SOURCE_DIR) + "/corpus/";

TEST(ModelCli, HouseJson) {
  CliRun r = run("model " + kCorpus + "house.off --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_NE(j["validation"].get<std::string>().find("closed, manifold"), std::string::npos);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["surfaces"].size(), 9u);
  EXPECT_EQ(j["curves"].size(), 16u);
  ASSERT_EQ(j["vertices"].size(), 9u);
  // vertices by input index: a..e (0..4) are 4-valent, f..i (5..8) 3-valent (Fig. 15)
  for (const auto& v : j["vertices"]) {
    int i = v["index"];
    EXPECT_EQ(v["valence"], i <= 4 ? 4 : 3) << "vertex " << i;
    EXPECT_TRUE(v["in_paper_table"].get<bool>());
    EXPECT_EQ(v["curves"].size(), v["valence"].get<std::size_t>());
  }
  EXPECT_EQ(j["vertices"][0]["point"], json::array({1.0, 1.0, 2.0}));  // a = the apex
  // curve ends are input indices; [a,b] has the roof dihedral 120, [f,g] 90, all convex
  std::set<std::pair<int, int>> ends;
  for (const auto& c : j["curves"]) {
    std::pair<int, int> e{c["ends"][0], c["ends"][1]};
    ends.insert(e);
    EXPECT_TRUE(c["convex"].get<bool>());
    if (e == std::pair{0, 1}) {
      EXPECT_NEAR(c["dihedral_deg"].get<double>(), 120, 1e-9);
    }
    if (e == std::pair{5, 6}) {
      EXPECT_NEAR(c["dihedral_deg"].get<double>(), 90, 1e-9);
    }
    EXPECT_EQ(c["surfaces"].size(), 2u);
  }
  EXPECT_TRUE(ends.count({0, 1}) && ends.count({1, 5}) && ends.count({5, 6}));
  EXPECT_TRUE(j["outside_paper_table"].empty());
}

TEST(ModelCli, TextOutputNamesValenceOutsideTheTable) {
  CliRun r = run("model " + kCorpus + "pentagonal_pyramid.off");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("valid solid"), std::string::npos);
  EXPECT_NE(r.out.find("outside the paper's table: valence 5"), std::string::npos) << r.out;
  CliRun j = run("model " + kCorpus + "pentagonal_pyramid.off --json");
  EXPECT_EQ(json::parse(j.out)["outside_paper_table"], json::array({0}));
}

TEST(ModelCli, BadModelExitsTwoWithOneLine) {
  fs::path p = fs::temp_directory_path() / ("funsheet_model_cli_open_" + std::to_string(::getpid()) + ".off");
  std::ofstream(p) << "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n";  // one face missing
  CliRun r = run("model " + p.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "funsheet: error: " + p.string() + ": not closed: 3 boundary edge(s), e.g. (0, 2)\n");
  CliRun u = run("model nowhere.xyz");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.err.find("nowhere.xyz: unknown model format"), std::string::npos);
}

TEST(ModelCli, SegmentOptionIsChecked) {
  CliRun r = run("model " + kCorpus + "cube.off --segment sideways");
  EXPECT_NE(r.code, 0);
}

// `model` and `classify` take --circle-sectors 4 or 8 (auto is generate's alone): any other
// value exits 2 with one line naming it, and 8 is read.
TEST(ModelCli, CircleSectorsAreFourOrEight) {
  for (const std::string cmd : {"model", "classify"})
    for (const std::string bad : {"auto", "6", "x"}) {
      CliRun r = run(cmd + " " + kCorpus + "cube.off --circle-sectors " + bad);
      EXPECT_EQ(r.code, 2) << cmd << " " << bad;
      EXPECT_EQ(r.err, "funsheet: error: --circle-sectors: " + bad + " not in {4,8} (see --help)\n") << cmd << " " << bad;
      EXPECT_TRUE(r.out.empty()) << cmd << " " << bad;
    }
  EXPECT_EQ(run("model " + kCorpus + "cube.off --circle-sectors 8").code, 0);
}

}  // namespace
