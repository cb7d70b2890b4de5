// Interoperability with independent implementations: Gmsh writes meshes we read (and reads
// ours), VTK's own reader (python3-vtk9) reads our VTK files, and VTK's writer produces
// VTK 5.1 files we read. Skipped with a message when gmsh or /usr/bin/python3 + vtk is absent.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "dual/sheets.hpp"
#include "io/mesh_io.hpp"
#include "mesh/grid.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "unit/io_test_util.hpp"

using namespace funsheet;
using funsheet::test::TempDir;

namespace {

bool have_gmsh() { return std::system("gmsh --version >/dev/null 2>&1") == 0; }
bool have_python_vtk() { return std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") == 0; }

int run(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

// A box [0,1]x[0,2]x[0,3] extruded with 2, 3 and 4 layers of recombined hexes.
const char* kBoxGeo = R"(Point(1) = {0, 0, 0, 1};
l[] = Extrude {1, 0, 0} { Point{1}; Layers{2}; };
s[] = Extrude {0, 2, 0} { Line{l[1]}; Layers{3}; Recombine; };
v[] = Extrude {0, 0, 3} { Surface{s[1]}; Layers{4}; Recombine; };
)";

}  // namespace

TEST(IoGmsh, ReadsGmshHexMeshInEveryFormat) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh not installed";
  TempDir dir;
  std::string geo = dir.write("box.geo", kBoxGeo);
  for (std::string fmt : {"msh22", "msh41", "vtk", "mesh"}) {
    SCOPED_TRACE(fmt);
    std::string out = dir.file("box_" + fmt + (fmt[0] == 'm' && fmt != "mesh" ? ".msh" : "." + fmt));
    ASSERT_EQ(run("gmsh " + geo + " -3 -format " + fmt + " -o " + out), 0);
    io::Warnings w;
    HexMesh m = io::read_hex_mesh(out, &w);
    // By construction: 2*3*4 hexes on 3*4*5 nodes; gmsh also saves the boundary quads
    // (2*(2*3 + 3*4 + 2*4) = 52), which are skipped with a warning.
    EXPECT_EQ(m.num_hexes(), 24);
    EXPECT_EQ(m.num_nodes(), 60);
    ASSERT_FALSE(w.empty());
    EXPECT_NE(w.back().find("52"), std::string::npos) << w.back();
    // Gmsh's node order is VTK's: the mesh is valid (consistent orientation, positive
    // Jacobians) and has the 2 + 3 + 4 sheets of a structured grid (Def. 3).
    Topology t = build_topology(m);
    EXPECT_TRUE(validate(m, t).empty());
    EXPECT_EQ(primal_sheets(m, t).count(), 9);
  }
}

TEST(IoGmsh, ReadsGmshTetMeshSurfaceTags) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh not installed";
  TempDir dir;
  std::string geo = dir.write("cube.geo", "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\nMesh.MeshSizeMax = 0.5;\n");
  for (std::string fmt : {"msh22", "msh41", "vtk", "mesh"}) {
    SCOPED_TRACE(fmt);
    std::string out = dir.file("cube_" + fmt + (fmt[0] == 'm' && fmt != "mesh" ? ".msh" : "." + fmt));
    ASSERT_EQ(run("gmsh " + geo + " -3 -format " + fmt + " -o " + out), 0);
    TetMesh m = io::read_tet_mesh(out);
    EXPECT_GT(m.tets.size(), 0u);
    // The cube has 6 faces: 6 distinct tags (VTK: inferred from gmsh's feature lines), and
    // all nodes of one tag's triangles lie on one face plane (one coordinate fixed at 0 or 1).
    std::set<int> tags(m.triangle_tags.begin(), m.triangle_tags.end());
    EXPECT_EQ(tags.size(), 6u);
    for (int tag : tags) {
      std::set<std::pair<int, double>> planes;  // (axis, value) shared by all nodes so far
      bool first = true;
      for (size_t i = 0; i < m.tagged_triangles.size(); ++i) {
        if (m.triangle_tags[i] != tag) continue;
        for (Index v : m.tagged_triangles[i]) {
          std::set<std::pair<int, double>> here;
          for (int a = 0; a < 3; ++a)
            if (m.nodes[v][a] == 0.0 || m.nodes[v][a] == 1.0) here.insert({a, m.nodes[v][a]});
          if (first) planes = here;
          else {
            std::set<std::pair<int, double>> keep;
            for (auto p : planes)
              if (here.count(p)) keep.insert(p);
            planes = keep;
          }
          first = false;
        }
      }
      EXPECT_EQ(planes.size(), 1u) << "tag " << tag;
    }
  }
}

TEST(IoGmsh, GmshReadsOurMshFiles) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh not installed";
  TempDir dir;
  HexMesh m = box_grid(3, 2, 2);
  for (int version : {41, 22}) {
    SCOPED_TRACE(version);
    std::string ours = dir.file("ours.msh"), back = dir.file("back.msh");
    io::write_hex_mesh(ours, m, {}, {false, version});
    // Gmsh re-saves what it read; we read that back.
    ASSERT_EQ(run("gmsh " + ours + " -save -format msh22 -o " + back), 0);
    HexMesh r = io::read_hex_mesh(back);
    EXPECT_EQ(r.num_hexes(), m.num_hexes());
    EXPECT_EQ(r.num_nodes(), m.num_nodes());
  }
  std::string medit = dir.file("ours.mesh"), back = dir.file("back2.msh");
  io::write_hex_mesh(medit, m);
  ASSERT_EQ(run("gmsh " + medit + " -save -format msh41 -o " + back), 0);
  EXPECT_EQ(io::read_hex_mesh(back).num_hexes(), m.num_hexes());
}

TEST(IoVtk, VtkReadsOurFilesWithFields) {
  if (!have_python_vtk()) GTEST_SKIP() << "/usr/bin/python3 with vtk (python3-vtk9) not available";
  TempDir dir;
  HexMesh m = box_grid(2, 2, 3);
  io::Fields f;
  io::Field sheet{"sheet", {}, 1, true};
  for (Index h = 0; h < m.num_hexes(); ++h) sheet.values.push_back(h);
  io::Field level{"level", std::vector<double>(m.nodes.size(), 0.5), 1, false};
  f.cell = {sheet};
  f.point = {level};
  std::string script = dir.write("check.py", R"(import sys, vtk
r = vtk.vtkUnstructuredGridReader()
r.SetFileName(sys.argv[1]); r.ReadAllScalarsOn(); r.ReadAllFieldsOn(); r.Update()
g = r.GetOutput()
s = g.GetCellData().GetArray("sheet")
l = g.GetPointData().GetArray("level")
types = set(g.GetCellType(i) for i in range(g.GetNumberOfCells()))
print(g.GetNumberOfPoints(), g.GetNumberOfCells(), sorted(types),
      int(sum(s.GetValue(i) for i in range(s.GetNumberOfTuples()))),
      sum(l.GetValue(i) for i in range(l.GetNumberOfTuples())), g.GetPoint(17))
)");
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    std::string path = dir.file("ours.vtk"), out = dir.file("out.txt");
    io::write_hex_mesh(path, m, f, {binary, 41});
    ASSERT_EQ(std::system(("/usr/bin/python3 " + script + " " + path + " > " + out).c_str()), 0);
    // 3*3*4 = 36 points, 12 hexes (type 12), sheet ids 0..11 sum to 66, 36 * 0.5 = 18.
    // Point 17 is (i, j, k) = (2, 2, 1) with 17 = 1*9 + 2*3 + 2: (1, 1, 1/3).
    EXPECT_EQ(test::read_file(out), "36 12 [12] 66 18.0 (1.0, 1.0, 0.3333333333333333)\n");
  }
}

TEST(IoVtk, ReadsVtk51FilesWrittenByVtk) {
  if (!have_python_vtk()) GTEST_SKIP() << "/usr/bin/python3 with vtk (python3-vtk9) not available";
  TempDir dir;
  std::string script = dir.write("make.py", R"(import sys, vtk
pts = vtk.vtkPoints()
for k in range(3):
    for j in range(2):
        for i in range(2):
            pts.InsertNextPoint(i, j, 0.5 * k)
g = vtk.vtkUnstructuredGrid(); g.SetPoints(pts)
n = lambda i, j, k: 4 * k + 2 * j + i
for k in range(2):
    g.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, [n(0,0,k), n(1,0,k), n(1,1,k), n(0,1,k),
                                           n(0,0,k+1), n(1,0,k+1), n(1,1,k+1), n(0,1,k+1)])
a = vtk.vtkIntArray(); a.SetName("sheet"); a.InsertNextValue(7); a.InsertNextValue(9)
g.GetCellData().AddArray(a)
w = vtk.vtkUnstructuredGridWriter(); w.SetFileName(sys.argv[1]); w.SetInputData(g)
if sys.argv[2] == "binary": w.SetFileTypeToBinary()
w.Write()
)");
  for (std::string mode : {"ascii", "binary"}) {
    SCOPED_TRACE(mode);
    std::string path = dir.file(mode + ".vtk");
    ASSERT_EQ(run("/usr/bin/python3 " + script + " " + path + " " + mode), 0);
    io::Fields f;
    HexMesh m = io::read_hex_mesh(path, nullptr, &f);
    ASSERT_EQ(m.num_nodes(), 12);
    ASSERT_EQ(m.num_hexes(), 2);
    EXPECT_EQ(m.hexes[1], (Hex{4, 5, 7, 6, 8, 9, 11, 10}));
    EXPECT_EQ(m.nodes[11], (Vec3{1, 1, 1}));
    ASSERT_EQ(f.cell.size(), 1u);
    EXPECT_EQ(f.cell[0].name, "sheet");
    EXPECT_EQ(f.cell[0].values, (std::vector<double>{7, 9}));
  }
}
