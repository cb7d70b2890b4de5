// Model files: OFF (own parser: vertex indices are the file's, per-vertex/face colours
// ignored), OBJ/STL/PLY through OpenMesh, VTK legacy tet meshes (model_tets.cpp).
#include "model/read_model.hpp"
#include "model/cad.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <charconv>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>

namespace funsheet {

namespace detail {
// model_tets.cpp
void read_vtk_tet_boundary(const std::string& path, std::vector<Vec3>& points,
                           std::vector<std::vector<Index>>& polygons, std::vector<int>& tags);
void read_medit_tet_boundary(const std::string& path, std::vector<Vec3>& points,
                             std::vector<std::vector<Index>>& polygons, std::vector<int>& tags);
}

namespace {


// OFF: "[C|N|ST...]OFF", then "nv nf ne", nv lines "x y z [...]", nf lines "n i1 .. in [...]".
// '#' starts a comment. Counts may follow the keyword on its line.
void read_off(const std::string& path, std::vector<Vec3>& pts, std::vector<std::vector<Index>>& polys) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  auto fail = [&](const std::string& w) { throw Error(path + ": " + w); };
  std::vector<std::string> lines;  // non-empty, comment-free lines
  std::string line;
  while (std::getline(in, line)) {
    auto h = line.find('#');
    if (h != std::string::npos) line.erase(h);
    if (line.find_first_not_of(" \t\r\n") != std::string::npos) lines.push_back(line);
  }
  if (lines.empty()) fail("empty file");
  std::istringstream head(lines[0]);
  std::string kw;
  head >> kw;
  if (kw.size() < 3 || kw.substr(kw.size() - 3) != "OFF") fail("not an OFF file (no OFF header)");
  if (kw.find("4") != std::string::npos || kw.find('n') != std::string::npos)
    fail("unsupported OFF variant " + kw);
  std::string rest;
  if (head >> rest && rest == "BINARY") fail("binary OFF is not supported");
  std::size_t next = 1;
  std::istringstream counts(rest.empty() ? "" : lines[0].substr(lines[0].find(kw) + kw.size()));
  long nv = -1, nf = -1;
  if (!(counts >> nv >> nf)) {
    if (next >= lines.size()) fail("truncated (no vertex and face counts)");
    std::istringstream c2(lines[next++]);
    if (!(c2 >> nv >> nf)) fail("bad counts line");
  }
  if (nv < 0 || nf < 0 || nv > 100000000 || nf > 100000000) fail("bad vertex/face counts");
  if (lines.size() < next + static_cast<std::size_t>(nv))
    fail("truncated: " + std::to_string(nv) + " vertices declared, " +
         std::to_string(lines.size() - next) + " lines follow");
  pts.resize(nv);
  for (long i = 0; i < nv; ++i) {
    std::istringstream s(lines[next++]);
    if (!(s >> pts[i].x >> pts[i].y >> pts[i].z)) fail("bad vertex line " + std::to_string(i));
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y) || !std::isfinite(pts[i].z))
      fail("vertex " + std::to_string(i) + " is not finite");
  }
  if (lines.size() < next + static_cast<std::size_t>(nf))
    fail("truncated: " + std::to_string(nf) + " faces declared, " +
         std::to_string(lines.size() - next) + " lines follow");
  polys.resize(nf);
  for (long f = 0; f < nf; ++f) {
    std::istringstream s(lines[next++]);
    long n;
    if (!(s >> n) || n < 0 || n > 1000000) fail("bad face line " + std::to_string(f));
    polys[f].resize(n);
    for (long k = 0; k < n; ++k) {
      long v;
      if (!(s >> v)) fail("face " + std::to_string(f) + ": fewer than " + std::to_string(n) + " vertex indices");
      if (v < 0 || v >= nv)
        fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " (only " +
             std::to_string(nv) + " vertices)");
      polys[f][k] = static_cast<Index>(v);
    }
  }
}

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;  // keep the file's coordinates (default is float)
  using Normal = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// OpenMesh reads a truncated STL without complaint: check the size of a binary STL against
// its triangle count, and that an ASCII STL ends with "endsolid".
void check_stl_complete(const std::string& path, std::ifstream& in) {
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&](const std::string& w) { throw Error(path + ": " + w); };
  // Binary STL headers may start with "solid" too: ASCII also needs a "facet" keyword.
  bool ascii_start = data.compare(0, 5, "solid") == 0 && data.find("facet", 5) != std::string::npos;
  if (data.size() >= 84) {
    std::uint32_t n = static_cast<unsigned char>(data[80]) | static_cast<unsigned char>(data[81]) << 8 |
                      static_cast<unsigned char>(data[82]) << 16 |
                      static_cast<std::uint32_t>(static_cast<unsigned char>(data[83])) << 24;
    std::uint64_t need = 84 + 50ull * n;
    if (data.size() == need) return;  // a complete binary STL (even if it starts with "solid")
    if (!ascii_start)
      fail("truncated binary STL: " + std::to_string(n) + " triangles declared (" + std::to_string(need) +
           " bytes), the file has " + std::to_string(data.size()) + " bytes");
  } else if (!ascii_start) {
    fail("truncated binary STL (shorter than its 84-byte header)");
  }
  if (data.rfind("endsolid") == std::string::npos) fail("truncated ASCII STL (no endsolid)");
}

// OBJ, STL, PLY through OpenMesh. OpenMesh duplicates the vertices of faces it cannot add
// (non-manifold or inconsistently oriented): welding exactly coincident points in
// build_brep undoes that, so build_brep sees the file's polygon soup and names the problem.
/// OBJ faces must name at least 3 vertices, each by a non-zero index among the vertices
/// defined so far (negative: counted back from the last); OpenMesh asserts on some that do
/// not (found by scripts/fuzz).
void check_obj_faces(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  long vertices = 0, number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream ls(line);
    std::string kw;
    if (!(ls >> kw)) continue;
    if (kw == "v") {
      ++vertices;
      continue;
    }
    if (kw != "f") continue;
    std::string tok;
    int n = 0;
    while (ls >> tok) {
      const std::string idx = tok.substr(0, tok.find('/'));
      long v = 0;
      auto [end, err] = std::from_chars(idx.data(), idx.data() + idx.size(), v);
      if (idx.empty() || err != std::errc() || end != idx.data() + idx.size() || v == 0 || v > vertices ||
          v < -vertices)
        throw Error(path + ": line " + std::to_string(number) + ": face refers to vertex '" + tok + "' (" +
                    std::to_string(vertices) + " vertices defined before it)");
      ++n;
    }
    if (n < 3) throw Error(path + ": line " + std::to_string(number) + ": face with " + std::to_string(n) + " vertices");
  }
}

void read_openmesh(const std::string& path, std::vector<Vec3>& pts, std::vector<std::vector<Index>>& polys) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Error(path + ": cannot open");
    if (lower_extension(path) == "stl") check_stl_complete(path, probe);
  }
  PolyMesh mesh;
  OpenMesh::IO::Options o;
  omerr().disable();
  omlog().disable();
  omout().disable();
  bool ok;
  if (lower_extension(path) == "obj") {
    // OpenMesh does not join OBJ continuation lines ("\" at the end of a line): do it here.
    std::ifstream in(path);
    std::string text, line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty() && line.back() == '\\') {
        line.back() = ' ';
        text += line;
      } else {
        text += line + '\n';
      }
    }
    check_obj_faces(path, text);
    std::istringstream is(text);
    ok = OpenMesh::IO::read_mesh(mesh, is, "obj", o);
  } else {
    ok = OpenMesh::IO::read_mesh(mesh, path, o);
  }
  omerr().enable();
  omlog().enable();
  omout().enable();
  if (!ok || mesh.n_faces() == 0)
    throw Error(path + ": cannot read a surface (empty, malformed or truncated ." + lower_extension(path) + " file)");
  pts.resize(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    auto p = mesh.point(v);
    pts[v.idx()] = {p[0], p[1], p[2]};
  }
  for (auto f : mesh.faces()) {
    std::vector<Index> poly;
    for (auto v : mesh.fv_range(f)) poly.push_back(v.idx());
    polys.push_back(std::move(poly));
  }
}

/// Whether --segment auto groups the facets by the feature angle (docs/models.md,
/// "Surfaces"): STL, OBJ, PLY and tet mesh boundaries made of triangles only. A file with one
/// polygon of more than three vertices (a quad, an n-gon) is a polygon model, its faces the
/// author's, and so is OFF, funsheet's own format whose faces keep their indices.
bool is_triangle_mesh(const std::string& ext, const std::vector<std::vector<Index>>& polys) {
  if (ext == "off") return false;
  return std::all_of(polys.begin(), polys.end(), [](const auto& p) { return p.size() == 3; });
}

}  // namespace

BRep read_model(const std::string& path, const ModelOptions& options) {
  if (is_cad_path(path)) return read_cad(path, options);
  std::string ext = lower_extension(path);
  std::vector<Vec3> pts;
  std::vector<std::vector<Index>> polys;
  std::vector<int> tags;
  if (ext == "off") {
    read_off(path, pts, polys);
  } else if (ext == "obj" || ext == "stl" || ext == "ply") {
    read_openmesh(path, pts, polys);
  } else if (ext == "vtk") {
    detail::read_vtk_tet_boundary(path, pts, polys, tags);
  } else if (ext == "mesh") {
    detail::read_medit_tet_boundary(path, pts, polys, tags);
  } else {
    throw Error(path + ": unknown model format '." + ext + "' (expected .off, .obj, .stl, .ply, a CAD part .step/.stp/.iges/.igs/.brep, or a tetrahedral .vtk / .mesh)");
  }
  bool has_tags = !tags.empty() && std::any_of(tags.begin(), tags.end(), [&](int t) { return t != tags[0]; });
  const bool tri_mesh = is_triangle_mesh(ext, polys);
  return build_brep(std::move(pts), std::move(polys), path, options, tri_mesh && !has_tags,
                    has_tags ? tags : std::vector<int>{});
}

}  // namespace funsheet
