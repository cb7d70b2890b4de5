// scripts/figures on a small subset: it writes non-empty PNGs whose IHDR size is the one the
// figure spec asks for (columns x panel width, rows x panel height). Skips without xvfb-run
// or without Debian's VTK for /usr/bin/python3.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

bool shell_ok(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()) == 0; }

/// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian); {0,0} if not a PNG.
std::pair<unsigned, unsigned> png_size(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char b[24] = {};
  if (!in.read(reinterpret_cast<char*>(b), 24)) return {0, 0};
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(sig, sig + 8, b) || std::string(reinterpret_cast<char*>(b + 12), 4) != "IHDR") return {0, 0};
  auto be = [&](int o) { return (unsigned(b[o]) << 24) | (unsigned(b[o + 1]) << 16) | (unsigned(b[o + 2]) << 8) | b[o + 3]; };
  return {be(16), be(20)};
}

}  // namespace

TEST(Figures, ScriptWritesPngsOfTheSpecifiedSize) {
  if (!shell_ok("command -v xvfb-run")) GTEST_SKIP() << "xvfb-run is missing (scripts/install-deps installs xvfb)";
  if (!shell_ok("/usr/bin/python3 -c 'import vtkmodules.vtkRenderingOpenGL2'"))
    GTEST_SKIP() << "/usr/bin/python3 has no VTK (python3-vtk9)";
  const fs::path src = FUNSHEET_SOURCE_DIR;
  const fs::path out = fs::temp_directory_path() / ("funsheet-figures-test-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string only = "fig1,fig13";
  std::string cmd = "'" + (src / "scripts/figures").string() + "' --only " + only + " --out '" + out.string() +
                    "' --bin '" + FUNSHEET_BIN + "'";
  ASSERT_EQ(std::system((cmd + " >/dev/null 2>&1").c_str()), 0) << cmd;

  std::ifstream specf(src / "paper_figures/figures.json");
  nlohmann::json spec = nlohmann::json::parse(specf);
  int checked = 0;
  for (const auto& fig : spec["figures"]) {
    std::string name = fig["name"];
    if (("," + only + ",").find("," + name + ",") == std::string::npos) continue;
    unsigned pw = fig["panel_size"][0], ph = fig["panel_size"][1];
    unsigned n = fig["panels"].size();
    unsigned cols = fig.value("columns", n), rows = (n + cols - 1) / cols;
    fs::path png = out / (name + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 1000u) << png;
    auto [w, h] = png_size(png);
    EXPECT_EQ(w, cols * pw) << png;
    EXPECT_EQ(h, rows * ph) << png;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  // An unknown figure name is an error (non-zero exit), not a silent no-op.
  EXPECT_FALSE(shell_ok(cmd.substr(0, cmd.find(" --only")) + " --only no_such_figure --out '" + out.string() +
                        "' --bin '" + FUNSHEET_BIN + "'"));
  fs::remove_all(out);
}
