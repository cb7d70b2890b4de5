// Cross-check of our Verdict scaled Jacobian and Jacobian against VTK's vtkMeshQuality
// (which calls Verdict) through Debian's python3-vtk9 (/usr/bin/python3). Skips with a
// message when that interpreter cannot import vtk.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "mesh/grid.hpp"
#include "ops/quality.hpp"

using namespace funsheet;
namespace fs = std::filesystem;

namespace {

bool have_python_vtk() {
  return std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") == 0;
}

// Minimal legacy VTK writer (ASCII, hexes = cell type 12), independent of src/io.
void write_vtk(const fs::path& path, const HexMesh& m) {
  std::ofstream o(path);
  o.precision(17);
  o << "# vtk DataFile Version 3.0\nquality cross-check\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  o << "POINTS " << m.nodes.size() << " double\n";
  for (auto& p : m.nodes) o << p.x << ' ' << p.y << ' ' << p.z << '\n';
  o << "CELLS " << m.hexes.size() << ' ' << 9 * m.hexes.size() << '\n';
  for (auto& h : m.hexes) {
    o << 8;
    for (Index n : h) o << ' ' << n;
    o << '\n';
  }
  o << "CELL_TYPES " << m.hexes.size() << '\n';
  for (size_t i = 0; i < m.hexes.size(); ++i) o << "12\n";
}

// Runs vtkMeshQuality on `path`; returns per cell (scaled Jacobian, Jacobian).
std::vector<std::array<double, 2>> vtk_quality(const fs::path& dir, const fs::path& mesh) {
  fs::path script = dir / "q.py", out = dir / "q.txt";
  std::ofstream(script) << R"(import sys, vtk
r = vtk.vtkUnstructuredGridReader(); r.SetFileName(sys.argv[1]); r.Update()
res = []
for measure in ('ScaledJacobian', 'Jacobian'):
    q = vtk.vtkMeshQuality(); q.SetInputData(r.GetOutput())
    getattr(q, 'SetHexQualityMeasureTo' + measure)(); q.Update()
    a = q.GetOutput().GetCellData().GetArray('Quality')
    res.append([a.GetValue(i) for i in range(a.GetNumberOfTuples())])
with open(sys.argv[2], 'w') as f:
    for s, j in zip(*res): f.write('%.17g %.17g\n' % (s, j))
)";
  std::string cmd = "/usr/bin/python3 " + script.string() + " " + mesh.string() + " " +
                    out.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::vector<std::array<double, 2>> v;
  std::ifstream in(out);
  double s, j;
  while (in >> s >> j) v.push_back({s, j});
  return v;
}

}  // namespace

TEST(QualityVtk, ScaledJacobianAndJacobianMatchVtkMeshQuality) {
  if (!have_python_vtk()) GTEST_SKIP() << "/usr/bin/python3 cannot import vtk (python3-vtk9)";
  fs::path dir = fs::temp_directory_path() / ("funsheet_quality_vtk_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::mt19937 rng(20120241);
  int compared = 0, negative = 0;
  // Jittered grids: mild (all positive), strong (some inverted corners), and a graded box.
  struct Case { int nx, ny, nz; double jitter; Vec3 size; };
  for (Case c : {Case{3, 3, 3, 0.15, {1, 1, 1}}, Case{4, 3, 2, 0.45, {2, 1, 1}},
                 Case{2, 2, 5, 0.8, {1, 1, 3}}, Case{3, 2, 2, 0.3, {10, 0.5, 2}}}) {
    HexMesh m = box_grid(c.nx, c.ny, c.nz, c.size);
    std::uniform_real_distribution<double> u(-1, 1);
    double hx = c.size.x / c.nx, hy = c.size.y / c.ny, hz = c.size.z / c.nz;
    for (auto& p : m.nodes)  // jitter every node, boundary too: Verdict does not care
      p += Vec3{u(rng) * hx, u(rng) * hy, u(rng) * hz} * c.jitter;
    fs::path file = dir / ("m" + std::to_string(compared) + ".vtk");
    write_vtk(file, m);
    auto ref = vtk_quality(dir, file);
    ASSERT_EQ(ref.size(), m.hexes.size());
    auto ours = hex_scaled_jacobians(m);
    for (Index h = 0; h < m.num_hexes(); ++h) {
      EXPECT_NEAR(ours[h], ref[h][0], 1e-9) << "hex " << h;
      EXPECT_NEAR(hex_jacobian(m, h), ref[h][1], 1e-9 * (1 + std::abs(ref[h][1]))) << "hex " << h;
      negative += ours[h] < 0;
    }
    ++compared;
  }
  // The strong jitters must exercise inverted corners too (else the check is one-sided).
  EXPECT_GT(negative, 0);
  fs::remove_all(dir);
}
