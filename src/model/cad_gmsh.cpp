// CAD parts through Gmsh's OpenCASCADE kernel (cad.hpp), by its C API (gmsh_api.hpp).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <map>
#include <set>

#include "mesh/union_find.hpp"
#include "model/brep.hpp"
#include "model/cad.hpp"
#include "model/gmsh_api.hpp"
#include "model/read_model.hpp"

namespace funsheet {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// OpenCASCADE's readers print to stdout/stderr themselves: both are sent to /dev/null while
/// one is alive (errors come back as Gmsh exceptions and become one line of ours).
class Quiet {
 public:
  Quiet() {
    std::fflush(stdout);
    std::fflush(stderr);
    out_ = ::dup(1);
    err_ = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::close(null);
    }
  }
  ~Quiet() {
    std::fflush(stdout);
    std::fflush(stderr);
    if (out_ >= 0) ::dup2(out_, 1), ::close(out_);
    if (err_ >= 0) ::dup2(err_, 2), ::close(err_);
  }
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;

 private:
  int out_ = -1, err_ = -1;
};


double angle_deg(const Vec3& a, const Vec3& b) {
  const double c = dot(a, b) / (norm(a) * norm(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / kPi;
}

/// The exact geometry of one part: its Gmsh model, and the faces of each BRep surface and
/// the edges between each pair of surfaces.
class GmshGeometry final : public CadGeometry {
 public:
  std::string model;
  std::vector<std::vector<int>> faces;           // per BRep surface, CAD face tags
  std::map<std::pair<int, int>, std::vector<int>> edges;  // (a < b) -> CAD edge tags
  std::vector<std::vector<std::string>> kinds;   // per BRep surface, per face
  ~GmshGeometry() override {
    try {
      gmsh_c::model_set_current(model);
      gmsh_c::model_remove();
    } catch (...) {
    }
  }

  /// The closest point over the faces of s. A face's closest point is that of its untrimmed
  /// surface, so a point outside the face's bounding box (a plane continued beyond its fillet)
  /// is not the face's: then the face's nearest point is on its edges.
  Vec3 closest_on_surface(int s, const Vec3& p) const override {
    gmsh_c::model_set_current(model);
    Vec3 best = p;
    double d = -1;
    for (int f : faces.at(s)) {
      Vec3 c = closest(2, {f}, p);
      const std::array<Vec3, 2>& box = face_box(f);
      const double m = 1e-6 * norm(box[1] - box[0]) + 1e-9;
      if (c.x < box[0].x - m || c.y < box[0].y - m || c.z < box[0].z - m || c.x > box[1].x + m ||
          c.y > box[1].y + m || c.z > box[1].z + m)
        c = closest(1, face_edges(f), p);
      const double dc = norm(c - p);
      if (d < 0 || dc < d) d = dc, best = c;
    }
    return best;
  }
  /// Points of the trimmed faces: a grid of n x n in each face's parameter box, the points
  /// Gmsh finds inside the face (its trimming) mapped onto it, and n along each edge.
  std::vector<Vec3> surface_samples(int s, int n) const override {
    gmsh_c::model_set_current(model);
    std::vector<Vec3> out;
    auto add = [&](int dim, int tag, const std::vector<double>& params) {
      const std::vector<double> xyz = gmsh_c::get_value(dim, tag, params);
      for (size_t i = 0; i + 2 < xyz.size(); i += 3) out.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
    };
    std::vector<double> lo, hi;
    for (int f : faces.at(s)) {
      gmsh_c::get_parametrization_bounds(2, f, lo, hi);
      if (lo.size() < 2 || hi.size() < 2) continue;
      std::vector<double> uv;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const std::vector<double> q = {lo[0] + (hi[0] - lo[0]) * (i + 0.5) / n, lo[1] + (hi[1] - lo[1]) * (j + 0.5) / n};
          if (gmsh_c::is_inside(2, f, q) > 0) uv.insert(uv.end(), q.begin(), q.end());
        }
      if (!uv.empty()) add(2, f, uv);
      for (int e : face_edges(f)) {
        gmsh_c::get_parametrization_bounds(1, e, lo, hi);
        if (lo.empty() || hi.empty()) continue;
        std::vector<double> t;
        for (int i = 0; i <= n; ++i) t.push_back(lo[0] + (hi[0] - lo[0]) * i / n);
        add(1, e, t);
      }
    }
    return out;
  }
  bool closest_on_curve(int a, int b, const Vec3& p, Vec3& out) const override {
    auto it = edges.find({std::min(a, b), std::max(a, b)});
    if (it == edges.end() || it->second.empty()) return false;
    out = closest(1, it->second, p);
    return true;
  }
  std::vector<std::string> surface_kinds(int s) const override { return kinds.at(s); }
  std::vector<int> surface_faces(int s) const override { return faces.at(s); }

 private:
  mutable std::map<int, std::array<Vec3, 2>> boxes_;          // per face, its bounding box
  const std::array<Vec3, 2>& face_box(int f) const {
    auto [it, fresh] = boxes_.try_emplace(f);
    if (fresh) {
      const std::vector<double> b = gmsh_c::get_bounding_box(2, f);
      if (b.size() == 6) it->second = {Vec3{b[0], b[1], b[2]}, Vec3{b[3], b[4], b[5]}};
      else it->second = {Vec3{-1e300, -1e300, -1e300}, Vec3{1e300, 1e300, 1e300}};
    }
    return it->second;
  }
  mutable std::map<int, std::vector<int>> boundary_edges_;  // per face, its edges
  const std::vector<int>& face_edges(int f) const {
    auto [it, fresh] = boundary_edges_.try_emplace(f);
    if (fresh)
      for (const auto& [dim, tag] : gmsh_c::get_boundary({{2, f}}, false, false, false))
        if (dim == 1) it->second.push_back(std::abs(tag));
    return it->second;
  }
  Vec3 closest(int dim, const std::vector<int>& tags, const Vec3& p) const {
    gmsh_c::model_set_current(model);
    Vec3 best = p;
    double d = -1;
    for (int tag : tags) {
      const std::vector<double> q = gmsh_c::get_closest_point(dim, tag, {p.x, p.y, p.z});
      if (q.size() < 3) continue;
      const Vec3 c{q[0], q[1], q[2]};
      const double dc = norm(c - p);
      if (d < 0 || dc < d) d = dc, best = c;
    }
    return best;
  }
};

}  // namespace

namespace {

/// Gmsh and OpenCASCADE are not hardened against malformed files: an exception thrown in
/// Gmsh's OpenMP meshing loop terminates the process (found by scripts/fuzz, fuzz_step). So
/// the import and the meshing are first run in a child process; when it dies, the file is
/// refused in one line, and only when it lives are they run here.
std::string probe_in_child(const std::string& path, const CadOptions& opt) {
  int fds[2];
  if (::pipe(fds) != 0) return "";  // no probe: go ahead
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return "";
  }
  if (pid == 0) {
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 1), ::dup2(null, 2);
    try {
      gmsh_c::model_add("funsheet_probe");
      gmsh_c::occ_import_shapes(path, false);
      gmsh_c::occ_synchronize();
      const std::vector<double> box = gmsh_c::get_bounding_box(-1, -1);
      const double diag = norm(Vec3{box[3], box[4], box[5]} - Vec3{box[0], box[1], box[2]});
      gmsh_c::set_number("Mesh.MeshSizeFromCurvature", opt.elements_per_circle);
      gmsh_c::set_number("Mesh.MeshSizeMax", opt.max_size_fraction * (diag > 0 ? diag : 1));
      gmsh_c::mesh_generate(2);
    } catch (...) {
    }
    const char ok = 1;
    [[maybe_unused]] ssize_t w = ::write(fds[1], &ok, 1);
    ::_exit(0);
  }
  ::close(fds[1]);
  char ok = 0;
  ssize_t r;
  do r = ::read(fds[0], &ok, 1);
  while (r < 0 && errno == EINTR);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (r == 1 && ok == 1 && WIFEXITED(status)) return "";
  return WIFSIGNALED(status) ? "Gmsh/OpenCASCADE crashed reading or meshing it (signal " +
                                   std::to_string(WTERMSIG(status)) + ")"
                             : "Gmsh/OpenCASCADE crashed reading or meshing it";
}

}  // namespace

std::string lower_extension(const std::string& path) {
  auto dot = path.find_last_of('.');
  auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

bool is_cad_path(const std::string& path) {
  const std::string e = lower_extension(path);
  return e == "step" || e == "stp" || e == "iges" || e == "igs" || e == "brep";
}

BRep read_cad(const std::string& path, const ModelOptions& model_options, const CadOptions& opt) {
  auto fail = [&](const std::string& why) { throw Error(path + ": " + why); };
  if (FILE* f = std::fopen(path.c_str(), "rb")) std::fclose(f);
  else fail("cannot open");
  gmsh_c::ensure_loaded();
  if (const std::string crash = probe_in_child(path, opt); !crash.empty()) fail(crash);
  static int parts = 0;
  auto geom = std::make_shared<GmshGeometry>();
  geom->model = "funsheet_cad_" + std::to_string(++parts);
  gmsh_c::model_add(geom->model);
  gmsh_c::model_set_current(geom->model);
  // Any failure from here on removes the part's model from Gmsh.
  struct Drop {
    bool armed = true;
    ~Drop() {
      if (!armed) return;
      try {
        gmsh_c::model_remove();
      } catch (...) {
      }
    }
  } drop;

  // The part: one volume whose boundary holds every face.
  try {
    Quiet q;
    gmsh_c::occ_import_shapes(path, false);
    gmsh_c::occ_synchronize();
  } catch (const Error& e) {
    fail("not a readable " + lower_extension(path) + " file (" + e.what() + ")");
  }
  const gmsh_c::DimTags volumes = gmsh_c::get_entities(3), surfaces = gmsh_c::get_entities(2);
  if (volumes.empty())
    fail(surfaces.empty() ? "no solid in the file (no volume, no surface)"
                          : "no volume: " + std::to_string(surfaces.size()) +
                                " faces that bound no solid (an open shell?); one solid is required");
  if (volumes.size() > 1) fail(std::to_string(volumes.size()) + " volumes; one solid is required");
  std::map<int, int> face_uses;
  for (auto [d, t] : gmsh_c::get_boundary(volumes, false, false, false)) ++face_uses[std::abs(t)];
  for (auto [d, t] : surfaces) {
    auto it = face_uses.find(t);
    if (it == face_uses.end()) fail("face " + std::to_string(t) + " is not on the volume's boundary (a non-manifold part)");
    if (it->second != 1) fail("face " + std::to_string(t) + " is on both sides of the volume (a non-manifold part)");
  }

  // Triangles of every face, sized by Gmsh from the curvature.
  const std::vector<double> box = gmsh_c::get_bounding_box(-1, -1);
  const double diag = norm(Vec3{box[3], box[4], box[5]} - Vec3{box[0], box[1], box[2]});
  if (!(diag > 0)) fail("the part has no extent");
  gmsh_c::set_number("Mesh.MeshSizeFromCurvature", opt.elements_per_circle);
  gmsh_c::set_number("Mesh.MeshSizeMax", opt.max_size_fraction * diag);
  gmsh_c::set_number("Mesh.MeshSizeMin", 0);
  try {
    Quiet q;
    gmsh_c::mesh_generate(2);
  } catch (const Error& e) {
    fail(std::string("Gmsh could not mesh the faces (") + e.what() + ")");
  }
  std::vector<std::size_t> node_tags;
  std::vector<double> xyz;
  gmsh_c::get_nodes(node_tags, xyz, -1, -1, true);
  std::map<std::size_t, Index> index_of;
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < node_tags.size(); ++i)
    if (index_of.emplace(node_tags[i], static_cast<Index>(points.size())).second)
      points.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  std::vector<std::vector<Index>> polygons;
  std::vector<int> polygon_face;  // CAD face tag of each triangle
  std::map<int, std::vector<Index>> face_triangles;
  for (auto [d, face] : surfaces) {
    std::vector<std::size_t> elems, nodes;
    gmsh_c::get_elements_by_type(2, face, elems, nodes);
    if (elems.empty()) fail("Gmsh gave face " + std::to_string(face) + " no triangle");
    for (std::size_t e = 0; e < elems.size(); ++e) {
      face_triangles[face].push_back(static_cast<Index>(polygons.size()));
      polygons.push_back({index_of.at(nodes[3 * e]), index_of.at(nodes[3 * e + 1]), index_of.at(nodes[3 * e + 2])});
      polygon_face.push_back(face);
    }
  }

  // One orientation for all triangles (across shared edges), outward (positive volume).
  {
    std::map<std::pair<Index, Index>, std::vector<Index>> at_edge;  // undirected edge -> triangles
    for (Index t = 0; t < static_cast<Index>(polygons.size()); ++t)
      for (int k = 0; k < 3; ++k) {
        Index a = polygons[t][k], b = polygons[t][(k + 1) % 3];
        at_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
      }
    for (auto& [e, ts] : at_edge)
      if (ts.size() != 2)
        fail("the faces' triangles do not close up: a mesh edge in " + std::to_string(ts.size()) +
             " triangles (an open or non-manifold part)");
    auto has_directed = [&](Index t, Index a, Index b) {
      for (int k = 0; k < 3; ++k)
        if (polygons[t][k] == a && polygons[t][(k + 1) % 3] == b) return true;
      return false;
    };
    std::vector<char> seen(polygons.size(), 0);
    for (Index s = 0; s < static_cast<Index>(polygons.size()); ++s) {
      if (seen[s]) continue;
      std::vector<Index> stack{s};
      seen[s] = 1;
      while (!stack.empty()) {
        const Index t = stack.back();
        stack.pop_back();
        for (int k = 0; k < 3; ++k) {
          const Index a = polygons[t][k], b = polygons[t][(k + 1) % 3];
          for (Index u : at_edge[{std::min(a, b), std::max(a, b)}]) {
            if (u == t || seen[u]) continue;
            if (has_directed(u, a, b)) std::swap(polygons[u][1], polygons[u][2]);  // must hold b -> a
            seen[u] = 1;
            stack.push_back(u);
          }
        }
      }
    }
    double volume = 0;
    for (const auto& t : polygons) volume += dot(points[t[0]], cross(points[t[1]], points[t[2]])) / 6;
    if (volume < 0)
      for (auto& t : polygons) std::swap(t[1], t[2]);
  }

  // Tangent faces are one surface: faces whose triangles meet at every mesh edge of a common
  // CAD edge within tangent_angle_deg of flat.
  UnionFind same(surfaces.size());
  std::map<int, int> face_index;
  for (std::size_t i = 0; i < surfaces.size(); ++i) face_index[surfaces[i].second] = static_cast<int>(i);
  auto normal = [&](Index t) {
    const auto& q = polygons[t];
    return cross(points[q[1]] - points[q[0]], points[q[2]] - points[q[0]]);
  };
  std::map<std::pair<Index, Index>, std::vector<Index>> tri_at;
  for (Index t = 0; t < static_cast<Index>(polygons.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      Index a = polygons[t][k], b = polygons[t][(k + 1) % 3];
      tri_at[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  // The angle between the two faces' outward normals along a CAD edge, sampled at 8 points of
  // its parameter range: the exact normals (the edge reparametrized on each face), turned
  // outward like the triangles beside the sample. 0 where they meet tangentially; the
  // interior dihedral is 180 minus it (convex) or 180 plus it (concave). Empty when the edge
  // cannot be reparametrized on a face.
  auto normal_angles = [&](int edge, const std::array<int, 2>& f) {
    std::vector<double> lo, hi, out;
    gmsh_c::get_parametrization_bounds(1, edge, lo, hi);
    if (lo.empty() || hi.empty()) return out;
    std::vector<double> ts;
    for (int k = 0; k < 8; ++k) ts.push_back(lo[0] + (hi[0] - lo[0]) * (k + 0.5) / 8);
    std::vector<std::size_t> elems, nodes;
    gmsh_c::get_elements_by_type(1, edge, elems, nodes);
    if (elems.empty()) return out;
    std::vector<double> xyz, nn[2];
    try {
      xyz = gmsh_c::get_value(1, edge, ts);
      for (int k = 0; k < 2; ++k) nn[k] = gmsh_c::get_normal(f[k], gmsh_c::reparametrize_on_surface(1, edge, ts, f[k]));
    } catch (const Error&) {
      return out;
    }
    if (xyz.size() != 3 * ts.size() || nn[0].size() != xyz.size() || nn[1].size() != xyz.size()) return out;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const Vec3 x{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
      std::size_t near = 0;  // the mesh segment of the edge nearest to the sample
      double d = -1;
      for (std::size_t e = 0; e < elems.size(); ++e) {
        const Vec3 m = (points[index_of.at(nodes[2 * e])] + points[index_of.at(nodes[2 * e + 1])]) * 0.5;
        if (d < 0 || norm(m - x) < d) d = norm(m - x), near = e;
      }
      const Index a = index_of.at(nodes[2 * near]), c = index_of.at(nodes[2 * near + 1]);
      const auto& tris = tri_at[{std::min(a, c), std::max(a, c)}];
      if (tris.size() != 2) return std::vector<double>{};
      Vec3 n[2];
      for (int k = 0; k < 2; ++k) {
        const Index t = polygon_face[tris[0]] == f[k] ? tris[0] : tris[1];
        n[k] = {nn[k][3 * i], nn[k][3 * i + 1], nn[k][3 * i + 2]};
        if (dot(n[k], normal(t)) < 0) n[k] = n[k] * -1.0;
      }
      out.push_back(angle_deg(n[0], n[1]));
    }
    return out;
  };
  std::map<int, std::vector<double>> edge_angles;
  const gmsh_c::DimTags curves = gmsh_c::get_entities(1);
  std::vector<std::pair<int, std::array<int, 2>>> edge_faces;  // CAD edge, its two faces
  for (auto [d, edge] : curves) {
    std::vector<int> up, down;
    gmsh_c::get_adjacencies(1, edge, up, down);
    std::set<int> fs(up.begin(), up.end());
    if (fs.size() != 2) continue;  // a seam (a face meeting itself) or a free edge
    const std::array<int, 2> f{*fs.begin(), *fs.rbegin()};
    edge_faces.push_back({edge, f});
    const std::vector<double> angles = normal_angles(edge, f);
    bool tangent = !angles.empty();
    for (double a : angles) tangent = tangent && a < opt.tangent_angle_deg;
    edge_angles[edge] = angles;
    if (tangent) same.join(face_index.at(f[0]), face_index.at(f[1]));
  }
  std::vector<int> tags(polygons.size());
  for (std::size_t t = 0; t < polygons.size(); ++t) tags[t] = same.find(face_index.at(polygon_face[t]));

  BRep b = build_brep(std::move(points), std::move(polygons), path, model_options, true, tags);

  // The BRep's surfaces and curves in CAD terms.
  geom->faces.assign(b.surfaces.size(), {});
  geom->kinds.assign(b.surfaces.size(), {});
  std::map<int, int> surface_of_face;
  for (auto& [face, ts] : face_triangles) {
    const int s = b.polygon_surface[ts.front()];
    surface_of_face[face] = s;
    geom->faces[s].push_back(face);
    geom->kinds[s].push_back(gmsh_c::get_type(2, face));
  }
  for (auto& [edge, f] : edge_faces) {
    const int a = surface_of_face.at(f[0]), c = surface_of_face.at(f[1]);
    if (a != c) geom->edges[{std::min(a, c), std::max(a, c)}].push_back(edge);
  }
  // Each curve's dihedral from the exact normals along its edges (the facets' normals are
  // chords' normals: a cylinder's rim would come out at 93 degrees, not 90); its convexity
  // from the facets.
  for (auto& k : b.curves) {
    auto it = geom->edges.find({std::min(k.surfaces[0], k.surfaces[1]), std::max(k.surfaces[0], k.surfaces[1])});
    if (it == geom->edges.end()) continue;
    double sum = 0;
    int n = 0;
    for (int edge : it->second)
      for (double a : edge_angles[edge]) sum += a, ++n;
    if (n == 0) continue;
    k.dihedral_deg = k.convex ? 180 - sum / n : 180 + sum / n;
  }
  b.cad = geom;
  drop.armed = false;  // the geometry owns the model now
  return b;
}

}  // namespace funsheet
