// `funsheet convert` and `funsheet info` as a user runs them (the FUNSHEET_BIN binary):
// exit codes, one-line errors naming the file, warnings on stderr, and no output file (nor a
// temporary one) left behind on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "io/mesh_io.hpp"
#include "mesh/grid.hpp"
#include "unit/io_test_util.hpp"

using namespace funsheet;
using funsheet::test::TempDir;

namespace {

struct CliRun {
  int code;
  std::string out, err;
};

CliRun funsheet_cli(const TempDir& d, const std::string& args) {
  std::string out = d.file("stdout.txt"), err = d.file("stderr.txt");
  int status = std::system((std::string(FUNSHEET_BIN) + " " + args + " >" + out + " 2>" + err).c_str());
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(out), test::read_file(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(CliConvert, ConvertsBetweenFormats) {
  TempDir d;
  HexMesh m = box_grid(2, 3, 4, {1, 0.5, 0.25});
  io::write_hex_mesh(d.file("in.mesh"), m);
  for (std::string out : {"out.vtk", "out.msh", "out2.mesh"}) {
    for (std::string opt : {"", out == "out.vtk" ? " --binary" : " --msh22"}) {
      SCOPED_TRACE(out + opt);
      CliRun r = funsheet_cli(d, "convert " + d.file("in.mesh") + " -o " + d.file(out) + opt);
      EXPECT_EQ(r.code, 0) << r.err;
      HexMesh back = io::read_hex_mesh(d.file(out));
      EXPECT_EQ(back.nodes, m.nodes);
      EXPECT_EQ(back.hexes, m.hexes);
    }
  }
}

TEST(CliConvert, PrintsReaderWarningsToStderr) {
  TempDir d;
  std::string in = d.write("q.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n"
                                     "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
                                     "Quadrilaterals\n1\n1 2 3 4 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n");
  CliRun r = funsheet_cli(d, "convert " + in + " -o " + d.file("q.vtk"));
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("warning: " + in + ": skipped lower-dimensional cells: Quadrilaterals: 1"), std::string::npos) << r.err;
}

TEST(CliConvert, MissingInputFailsWithOneLineAndWritesNothing) {
  TempDir d;
  CliRun r = funsheet_cli(d, "convert " + d.file("none.vtk") + " -o " + d.file("out.msh"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(d.file("none.vtk")), std::string::npos) << r.err;
  EXPECT_TRUE(d.entries().empty());
}

TEST(CliConvert, BadInputLeavesNoOutputAndKeepsAnOldOne) {
  TempDir d;
  std::string in = d.write("bad.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n0 0 0\n");
  CliRun r = funsheet_cli(d, "convert " + in + " -o " + d.file("out.msh"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(in), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_EQ(d.entries(), std::vector<std::string>{"bad.vtk"});
  // An existing output is left as it was.
  d.write("out.msh", "old");
  EXPECT_EQ(funsheet_cli(d, "convert " + in + " -o " + d.file("out.msh")).code, 2);
  EXPECT_EQ(test::read_file(d.file("out.msh")), "old");
  EXPECT_EQ(d.entries(), (std::vector<std::string>{"bad.vtk", "out.msh"}));
}

TEST(CliConvert, UnknownOutputExtensionFailsBeforeReading) {
  TempDir d;
  io::write_hex_mesh(d.file("in.vtk"), box_grid(1, 1, 1));
  CliRun r = funsheet_cli(d, "convert " + d.file("in.vtk") + " -o " + d.file("out.stl"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown extension '.stl'"), std::string::npos) << r.err;
  EXPECT_EQ(d.entries(), std::vector<std::string>{"in.vtk"});
}

TEST(CliConvert, UsageErrorsAndHelp) {
  TempDir d;
  EXPECT_NE(funsheet_cli(d, "convert").code, 0);  // IN and -o are required
  CliRun help = funsheet_cli(d, "convert --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--output"), std::string::npos);
}

TEST(CliInfo, PrintsCountsOfAStructuredGrid) {
  TempDir d;
  io::write_hex_mesh(d.file("g.msh"), box_grid(2, 3, 4));
  CliRun r = funsheet_cli(d, "info " + d.file("g.msh"));
  EXPECT_EQ(r.code, 0) << r.err;
  // By hand: 3*4*5 = 60 nodes, 24 hexes, 2 + 3 + 4 = 9 sheets (one per layer), and one chord
  // per column along each axis: 3*4 + 2*4 + 2*3 = 26; boundary quads 2*(6 + 8 + 12) = 52.
  for (std::string line : {"nodes 60\n", "hexes 24\n", "sheets 9\n", "chords 26\n", "boundary_faces 52\n"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << r.out;
}
