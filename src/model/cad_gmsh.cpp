// CAD parts through Gmsh's OpenCASCADE kernel (cad.hpp), by its C API (gmsh_api.hpp).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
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

/// The bounding-box diagonal of the current Gmsh model (0 when it has no extent).
double model_diagonal() {
  const std::vector<double> box = gmsh_c::get_bounding_box(-1, -1);
  return norm(Vec3{box[3], box[4], box[5]} - Vec3{box[0], box[1], box[2]});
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
      std::vector<double> q;
      try {
        q = gmsh_c::get_closest_point(dim, tag, {p.x, p.y, p.z});
      } catch (const Error&) {  // an edge without a curve ("curve is null"), e.g. where a
        if (dim != 1) throw;    // blend's corner patch closes: its point is its neighbours' end
        continue;
      }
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
/// the import and the meshing are first run in a child process, and only when it lives are
/// they run here; the imprint of the axial planes is run in a child only, which sends its
/// facets back. Returns what `work` returned in the child; `crash` says how the child died
/// (empty when it lived); an Error thrown by `work` is thrown here. Without a child (no pipe,
/// no fork), `work` runs here.
/// The child is stopped after opt.time_limit_s seconds (OpenCASCADE can spin or swell on a
/// damaged file).
std::string in_child(const std::function<std::string()>& work, std::string& crash, const CadOptions& opt) {
  crash.clear();
  int fds[2];
  if (::pipe(fds) != 0) return work();
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return work();
  }
  if (pid == 0) {
    ::close(fds[0]);
    if (opt.time_limit_s > 0) {
      std::signal(SIGALRM, SIG_DFL);  // (a host's handler, e.g. libFuzzer's, would keep it alive)
      ::alarm(static_cast<unsigned>(std::ceil(opt.time_limit_s)));
    }
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 1), ::dup2(null, 2);
    std::string out(1, 'r');  // 'r': what work returned follows; 'e': its error
    try {
      out += work();
    } catch (const Error& e) {
      out = std::string("e") + e.what();
    } catch (...) {
      out = "eunknown error";
    }
    for (std::size_t at = 0; at < out.size();) {
      const ssize_t w = ::write(fds[1], out.data() + at, out.size() - at);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) break;
      at += static_cast<std::size_t>(w);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string got;
  char buf[65536];
  for (;;) {
    const ssize_t r = ::read(fds[0], buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    got.append(buf, static_cast<std::size_t>(r));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (got.empty() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    crash = WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM
                ? "(stopped after " + std::to_string(static_cast<int>(std::ceil(opt.time_limit_s))) + " s)"
            : WIFSIGNALED(status) ? "(signal " + std::to_string(WTERMSIG(status)) + ")"
                                  : "(it stopped unfinished)";
    return "";
  }
  if (got[0] == 'e') throw Error(got.substr(1));
  return got.substr(1);
}

std::string probe_in_child(const std::string& path, const CadOptions& opt) {
  std::string crash;
  in_child(
      [&] {
        try {  // (errors are said by the run here)
          gmsh_c::model_add("funsheet_probe");
          gmsh_c::occ_import_shapes(path, false);
          gmsh_c::occ_synchronize();
          const double diag = model_diagonal();
          gmsh_c::set_number("Mesh.MeshSizeFromCurvature", opt.elements_per_circle);
          gmsh_c::set_number("Mesh.MeshSizeMax", opt.max_size_fraction * (diag > 0 ? diag : 1));
          gmsh_c::mesh_generate(2);
        } catch (...) {
        }
        return std::string();
      },
      crash, opt);
  if (crash.empty()) return "";
  return (crash.rfind("(stopped", 0) == 0 ? "Gmsh/OpenCASCADE did not finish reading or meshing it "
                                          : "Gmsh/OpenCASCADE crashed reading or meshing it ") +
         crash;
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

namespace {

/// A meshing of the part's faces: points, triangles and the part's face of each triangle.
struct Facets {
  std::vector<Vec3> points;
  std::map<std::size_t, Index> index_of;  // Gmsh node tag -> point
  std::vector<std::vector<Index>> polygons;
  std::vector<int> polygon_face;                 // the part's face of each triangle
  std::map<int, std::vector<Index>> face_triangles;
};

/// Facets and the axial planes' points as bytes (from the child that imprinted them).
template <class T>
void put(std::string& out, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}
template <class T>
std::vector<T> get(const std::string& in, std::size_t& at) {
  std::uint64_t n = 0;
  if (in.size() - at < sizeof n) throw Error("the imprint's child sent too little");
  std::memcpy(&n, in.data() + at, sizeof n);
  at += sizeof n;
  if (n > (in.size() - at) / sizeof(T)) throw Error("the imprint's child sent too little");
  std::vector<T> v(n);
  std::memcpy(v.data(), in.data() + at, n * sizeof(T));
  at += n * sizeof(T);
  return v;
}
std::string pack(const Facets& f, const std::vector<BRep::AxialPlane>& planes) {
  std::string out;
  put(out, f.points);
  std::vector<Index> tri;
  for (const auto& t : f.polygons) tri.insert(tri.end(), t.begin(), t.end());
  put(out, tri);
  put(out, f.polygon_face);
  for (const auto& pl : planes) put(out, pl.points);
  return out;
}
Facets unpack(const std::string& in, std::vector<BRep::AxialPlane>& planes) {
  Facets f;
  std::size_t at = 0;
  f.points = get<Vec3>(in, at);
  const std::vector<Index> tri = get<Index>(in, at);
  for (std::size_t i = 0; i + 2 < tri.size(); i += 3) f.polygons.push_back({tri[i], tri[i + 1], tri[i + 2]});
  f.polygon_face = get<int>(in, at);
  for (auto& pl : planes) pl.points = get<Index>(in, at);
  if (f.polygon_face.size() != f.polygons.size() || at != in.size()) throw Error("the imprint's child sent garbage");
  for (const auto& t : f.polygons)
    for (Index v : t)
      if (v < 0 || v >= static_cast<Index>(f.points.size())) throw Error("the imprint's child sent garbage");
  for (const auto& pl : planes)
    for (Index v : pl.points)
      if (v < 0 || v >= static_cast<Index>(f.points.size())) throw Error("the imprint's child sent garbage");
  return f;
}

/// Gmsh's triangles of the current model, one orientation for all (across shared edges),
/// outward (positive volume). `pieces[i]` are the current model's faces that make up the
/// part's face `faces[i]` (itself, or its pieces after the imprint); each triangle is tagged
/// with that face. Points are Gmsh's nodes that the triangles use: those of `leading` first,
/// in that order, then in Gmsh's order.
Facets facets_of(const gmsh_c::DimTags& faces, const std::vector<gmsh_c::DimTags>& pieces,
                 const std::vector<std::size_t>& leading, const std::function<void(const std::string&)>& fail) {
  Facets f;
  std::vector<std::array<std::size_t, 3>> tris;
  std::set<std::size_t> used;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const int face = faces[i].second;
    std::size_t before = tris.size();
    for (auto [d, piece] : pieces[i]) {
      std::vector<std::size_t> elems, nodes;
      gmsh_c::get_elements_by_type(2, piece, elems, nodes);
      for (std::size_t e = 0; e < elems.size(); ++e) {
        tris.push_back({nodes[3 * e], nodes[3 * e + 1], nodes[3 * e + 2]});
        used.insert(nodes.begin() + 3 * e, nodes.begin() + 3 * e + 3);
        f.face_triangles[face].push_back(static_cast<Index>(f.polygon_face.size()));
        f.polygon_face.push_back(face);
      }
    }
    if (tris.size() == before) fail("Gmsh gave face " + std::to_string(face) + " no triangle");
  }
  std::vector<std::size_t> node_tags;
  std::vector<double> xyz;
  gmsh_c::get_nodes(node_tags, xyz, -1, -1, true);
  std::map<std::size_t, std::size_t> at;  // node tag -> position in xyz
  for (std::size_t i = 0; i < node_tags.size(); ++i) at.emplace(node_tags[i], i);
  auto add = [&](std::size_t tag) {
    auto it = at.find(tag);
    if (it == at.end() || !used.count(tag)) return;
    if (f.index_of.emplace(tag, static_cast<Index>(f.points.size())).second)
      f.points.push_back({xyz[3 * it->second], xyz[3 * it->second + 1], xyz[3 * it->second + 2]});
  };
  for (std::size_t tag : leading) add(tag);
  for (std::size_t tag : node_tags) add(tag);
  for (const auto& t : tris) {
    for (std::size_t n : t)
      if (!f.index_of.count(n)) fail("Gmsh gave a triangle a node it does not list");
    f.polygons.push_back({f.index_of.at(t[0]), f.index_of.at(t[1]), f.index_of.at(t[2])});
  }

  std::map<std::pair<Index, Index>, std::vector<Index>> at_edge;  // undirected edge -> triangles
  auto& polygons = f.polygons;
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
  for (const auto& t : polygons) volume += dot(f.points[t[0]], cross(f.points[t[1]], f.points[t[2]])) / 6;
  if (volume < 0)
    for (auto& t : polygons) std::swap(t[1], t[2]);
  return f;
}

/// Distance from p to the polyline of curve k.
double distance_to_curve(const BRep& b, const BRep::Curve& k, const Vec3& p) {
  double d = 1e300;
  for (std::size_t i = 0; i + 1 < k.points.size(); ++i) {
    const Vec3 a = b.points[k.points[i]], e = b.points[k.points[i + 1]] - a;
    const double l2 = dot(e, e);
    const double t = l2 > 0 ? std::clamp(dot(p - a, e) / l2, 0.0, 1.0) : 0.0;
    d = std::min(d, norm(a + e * t - p));
  }
  return d;
}

/// Gives `c` (the part meshed with its axial planes imprinted) the ids of `first` (meshed
/// without): its surfaces are tagged with first's (`tags`) and its vertices ordered as
/// first's already; its curves are renumbered (the curve of first between the same surfaces
/// and vertices nearest its middle), each closed one turned and started as first's, with
/// first's dihedral angles (from the exact normals) and surface planes. Throws Error when the
/// two BReps differ in more than their facets.
void take_ids(BRep& c, const BRep& first, const std::vector<int>& tags, double tol) {
  auto differ = [](const std::string& what) { throw Error("the imprint changed " + what); };
  if (c.surfaces.size() != first.surfaces.size()) differ("the number of surfaces");
  for (std::size_t t = 0; t < tags.size(); ++t)
    if (c.polygon_surface[t] != tags[t]) differ("the surfaces");
  // Whether a surface is planar, its plane or mean normal: first's (a face planar only within
  // the tolerance may come out either way from two meshings).
  for (std::size_t s = 0; s < c.surfaces.size(); ++s) {
    c.surfaces[s].planar = first.surfaces[s].planar;
    c.surfaces[s].normal = first.surfaces[s].normal;
    c.surfaces[s].offset = first.surfaces[s].offset;
  }
  if (c.vertices.size() != first.vertices.size()) differ("the number of vertices");
  for (std::size_t v = 0; v < c.vertices.size(); ++v)
    if (norm(c.points[c.vertices[v].point] - first.points[first.vertices[v].point]) > tol)
      differ("vertex " + std::to_string(v));
  if (c.curves.size() != first.curves.size() || c.genus != first.genus) differ("the curves");
  auto sorted = [](std::array<int, 2> a) {
    if (a[0] > a[1]) std::swap(a[0], a[1]);
    return a;
  };
  std::vector<int> to(c.curves.size(), -1);
  std::vector<char> taken(first.curves.size(), 0);
  for (std::size_t i = 0; i < c.curves.size(); ++i) {
    const BRep::Curve& k = c.curves[i];
    const Vec3 mid = c.points[k.points[k.points.size() / 2]];
    double best = 1e300;
    for (std::size_t r = 0; r < first.curves.size(); ++r) {
      const BRep::Curve& q = first.curves[r];
      if (sorted(q.surfaces) != sorted(k.surfaces) || sorted(q.vertices) != sorted(k.vertices)) continue;
      if (const double d = distance_to_curve(first, q, mid); d < best) best = d, to[i] = static_cast<int>(r);
    }
    if (to[i] < 0 || taken[to[i]]++) differ("the curves");
  }
  std::vector<BRep::Curve> curves(c.curves.size());
  for (std::size_t i = 0; i < c.curves.size(); ++i) {
    BRep::Curve k = std::move(c.curves[i]);
    const BRep::Curve& q = first.curves[to[i]];
    if (k.surfaces != q.surfaces && k.vertices[0] == k.vertices[1]) {  // closed, or a loop
      std::reverse(k.points.begin(), k.points.end());
      std::swap(k.surfaces[0], k.surfaces[1]);
    }
    if (k.surfaces != q.surfaces || k.vertices != q.vertices || k.convex != q.convex)
      differ("curve " + std::to_string(to[i]));
    if (k.vertices[0] < 0 && k.points.size() > 2) {  // closed: from where first's starts, if on it
      const Vec3 start = first.points[q.points.front()];
      k.points.pop_back();
      for (std::size_t j = 0; j < k.points.size(); ++j)
        if (norm(c.points[k.points[j]] - start) <= tol) {
          std::rotate(k.points.begin(), k.points.begin() + static_cast<long>(j), k.points.end());
          break;
        }
      k.points.push_back(k.points.front());
    }
    k.dihedral_deg = q.dihedral_deg;
    curves[to[i]] = std::move(k);
  }
  c.curves = std::move(curves);
  for (auto& S : c.surfaces) S.curves.clear();
  for (std::size_t k = 0; k < c.curves.size(); ++k)
    for (int s : c.curves[k].surfaces) {
      auto& sc = c.surfaces[s].curves;
      if (sc.empty() || sc.back() != static_cast<int>(k)) sc.push_back(static_cast<int>(k));
    }
  for (std::size_t s = 0; s < c.surfaces.size(); ++s)
    if (c.surfaces[s].curves != first.surfaces[s].curves) differ("the curves of surface " + std::to_string(s));
  for (std::size_t v = 0; v < c.vertices.size(); ++v) {
    auto& vc = c.vertices[v].curves;
    for (int& k : vc) k = to[k];
    std::rotate(vc.begin(), std::min_element(vc.begin(), vc.end()), vc.end());
    if (vc != first.vertices[v].curves) differ("the curves at vertex " + std::to_string(v));
  }
}

/// The Gmsh model of a part meshed with its axial planes imprinted, removed on leaving.
struct ImprintModel {
  std::string name, back;
  ImprintModel(std::string n, std::string b) : name(std::move(n)), back(std::move(b)) { gmsh_c::model_add(name); }
  ~ImprintModel() {
    try {
      gmsh_c::model_set_current(name);
      gmsh_c::model_remove();
      gmsh_c::model_set_current(back);
    } catch (...) {
    }
  }
};

/// The part's faces meshed again with the axial planes imprinted (see read_cad), in a Gmsh
/// model of their own: the triangles of each face's pieces tagged with the face (`faces`:
/// the part's faces as read, its first import's tags), the points at `cad_vertices` first,
/// and each plane's `points`, the nodes of its lines. Throws Error when it cannot.
Facets imprinted_facets(const std::string& path, const std::string& model, std::vector<BRep::AxialPlane>& planes,
                        const gmsh_c::DimTags& faces, const std::vector<Vec3>& cad_vertices, const CadOptions& opt,
                        double diag) {
  auto fail = [](const std::string& why) { throw Error(why); };
  ImprintModel m(model + "_imprint", model);
  std::vector<gmsh_c::DimTags> children;
  {
    Quiet q;
    gmsh_c::occ_import_shapes(path, false);
    gmsh_c::occ_synchronize();
    if (gmsh_c::get_entities(2) != faces) fail("its faces read differently the second time");
    gmsh_c::occ_remove(gmsh_c::get_entities(3), false);  // the faces stay, free
    // Each plane as a square through its axis, 4 diagonals wide: it crosses the whole part.
    gmsh_c::DimTags tools;
    for (const BRep::AxialPlane& pl : planes) {
      const Vec3 c = pl.through[0], d = normalized(pl.through[1] - c), e = normalized(cross(pl.normal, d));
      const double h = 2 * diag;
      std::vector<std::array<double, 3>> corners;
      for (auto [s, t] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        const Vec3 x = c + d * (s * h) + e * (t * h);
        corners.push_back({x.x, x.y, x.z});
      }
      tools.push_back({2, gmsh_c::occ_add_plane_polygon(corners)});
    }
    gmsh_c::occ_fragment(faces, tools, children);
    gmsh_c::occ_synchronize();
  }
  if (children.size() != faces.size() + planes.size()) fail("OpenCASCADE's fragment gave no history");
  const std::vector<gmsh_c::DimTags> pieces(children.begin(), children.begin() + static_cast<long>(faces.size()));
  std::set<std::pair<int, int>> kept;
  for (const auto& p : pieces) kept.insert(p.begin(), p.end());
  // The lines of each plane on the boundary: the edges of its pieces (those off the part are
  // removed with them below).
  std::vector<std::set<int>> lines(planes.size());
  std::set<std::pair<int, int>> off;  // (two planes may share pieces)
  for (std::size_t k = 0; k < planes.size(); ++k)
    for (const auto& dt : children[faces.size() + k])
      if (!kept.count(dt)) {
        off.insert(dt);
        for (auto [d, t] : gmsh_c::get_boundary({dt}, false, false, false)) lines[k].insert(std::abs(t));
      }
  {
    Quiet q;
    gmsh_c::occ_remove(gmsh_c::DimTags(off.begin(), off.end()), true);
    gmsh_c::occ_synchronize();
    gmsh_c::set_number("Mesh.MeshSizeFromCurvature", opt.elements_per_circle);
    gmsh_c::set_number("Mesh.MeshSizeMax", opt.max_size_fraction * diag);
    gmsh_c::set_number("Mesh.MeshSizeMin", 0);
    gmsh_c::mesh_generate(2);
  }
  // The CAD vertices first, in first's order, so that the BRep's vertices come out in it.
  const double tol = 1e-9 * diag;
  std::vector<std::size_t> leading;
  {
    std::vector<std::pair<std::size_t, Vec3>> nodes;
    for (auto [d, t] : gmsh_c::get_entities(0)) {
      std::vector<std::size_t> tags;
      std::vector<double> xyz;
      gmsh_c::get_nodes(tags, xyz, 0, t, true);
      for (std::size_t i = 0; i < tags.size(); ++i) nodes.push_back({tags[i], {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}});
    }
    for (const Vec3& v : cad_vertices) {
      bool found = false;
      for (const auto& [tag, x] : nodes)
        if (norm(x - v) <= tol) leading.push_back(tag), found = true;
      if (!found) fail("a CAD vertex has no node after the imprint");
    }
  }
  Facets f = facets_of(faces, pieces, leading, fail);
  // Each plane's points: the nodes of its lines, put exactly on it by exact_planar.
  const std::set<std::pair<int, int>> curves_now = [] {
    const gmsh_c::DimTags e = gmsh_c::get_entities(1);
    return std::set<std::pair<int, int>>(e.begin(), e.end());
  }();
  for (std::size_t k = 0; k < planes.size(); ++k) {
    std::set<Index> on;
    for (int line : lines[k]) {
      if (!curves_now.count({1, line})) continue;
      std::vector<std::size_t> nt;
      std::vector<double> xyz;
      gmsh_c::get_nodes(nt, xyz, 1, line, true);
      for (std::size_t n : nt)
        if (auto it = f.index_of.find(n); it != f.index_of.end()) on.insert(it->second);
    }
    for (Index p : on)
      if (std::abs(dot(f.points[p] - planes[k].through[0], planes[k].normal)) > 1e-6 * diag)
        fail("a node of its line is off an axial plane");
    if (on.empty()) fail("an axial plane meets no face");
    planes[k].points.assign(on.begin(), on.end());
  }
  return f;
}

/// The part with the facets of the imprint, with the ids of `first` (the part meshed
/// without the planes; take_ids). `surface_of_face`: the faces' surfaces in first.
BRep imprinted(const std::string& path, Facets f, std::vector<BRep::AxialPlane> planes, const BRep& first,
               const std::map<int, int>& surface_of_face, const ModelOptions& model_options, double diag) {
  std::vector<int> tags(f.polygons.size());
  for (std::size_t t = 0; t < tags.size(); ++t) tags[t] = surface_of_face.at(f.polygon_face[t]);
  BRep c = build_brep(std::move(f.points), std::move(f.polygons), path, model_options, true, tags);
  take_ids(c, first, tags, 1e-9 * diag);
  c.axial_planes = std::move(planes);
  return c;
}

using FailFn = std::function<void(const std::string&)>;

/// Imports the part into the current Gmsh model: one volume whose boundary holds every face
/// once. Returns its faces.
gmsh_c::DimTags import_part(const std::string& path, const FailFn& fail) {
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
  return surfaces;
}

/// Triangles of every face, sized by Gmsh from the curvature. Returns the part's diagonal.
double mesh_faces(const CadOptions& opt, const FailFn& fail) {
  const double diag = model_diagonal();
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
  return diag;
}

/// The triangles at each mesh edge (a sorted node pair).
using TrianglesAt = std::map<std::pair<Index, Index>, std::vector<Index>>;

/// The angle between the two faces' outward normals along a CAD edge, sampled at 8 points of
/// its parameter range: the exact normals (the edge reparametrized on each face), turned
/// outward like the triangles beside the sample. 0 where they meet tangentially; the interior
/// dihedral is 180 minus it (convex) or 180 plus it (concave). Empty when the edge cannot be
/// reparametrized on a face.
std::vector<double> normal_angles(const Facets& facets, const TrianglesAt& tri_at, int edge, const std::array<int, 2>& f) {
  const auto& points = facets.points;
  const auto& index_of = facets.index_of;
  auto normal = [&](Index t) {
    const auto& q = facets.polygons[t];
    return cross(points[q[1]] - points[q[0]], points[q[2]] - points[q[0]]);
  };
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
    auto at = tri_at.find({std::min(a, c), std::max(a, c)});
    if (at == tri_at.end() || at->second.size() != 2) return std::vector<double>{};
    const auto& tris = at->second;
    Vec3 n[2];
    for (int k = 0; k < 2; ++k) {
      const Index t = facets.polygon_face[tris[0]] == f[k] ? tris[0] : tris[1];
      n[k] = {nn[k][3 * i], nn[k][3 * i + 1], nn[k][3 * i + 2]};
      if (dot(n[k], normal(t)) < 0) n[k] = n[k] * -1.0;
    }
    out.push_back(angle_deg(n[0], n[1]));
  }
  return out;
}

/// The CAD edges between two faces, with the normal angles sampled along each.
struct CadEdges {
  std::vector<std::pair<int, std::array<int, 2>>> faces;  // CAD edge, its two faces
  std::map<int, std::vector<double>> angles;
};

/// Tangent faces are one surface: faces whose triangles meet at every mesh edge of a common
/// CAD edge within tangent_angle_deg of flat. Returns each triangle's surface tag.
std::vector<int> tangent_surface_tags(const Facets& facets, const gmsh_c::DimTags& surfaces, const CadOptions& opt,
                                      CadEdges& edges) {
  const auto& polygons = facets.polygons;
  UnionFind same(surfaces.size());
  std::map<int, int> face_index;
  for (std::size_t i = 0; i < surfaces.size(); ++i) face_index[surfaces[i].second] = static_cast<int>(i);
  TrianglesAt tri_at;
  for (Index t = 0; t < static_cast<Index>(polygons.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      Index a = polygons[t][k], b = polygons[t][(k + 1) % 3];
      tri_at[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  std::vector<std::array<int, 2>> sharp;  // the face indices at each edge that is not tangent
  for (auto [d, edge] : gmsh_c::get_entities(1)) {
    std::vector<int> up, down;
    gmsh_c::get_adjacencies(1, edge, up, down);
    std::set<int> fs(up.begin(), up.end());
    if (fs.size() != 2) continue;  // a seam (a face meeting itself) or a free edge
    const std::array<int, 2> f{*fs.begin(), *fs.rbegin()};
    edges.faces.push_back({edge, f});
    const std::vector<double> angles = normal_angles(facets, tri_at, edge, f);
    bool tangent = !angles.empty();
    for (double a : angles) tangent = tangent && a < opt.tangent_angle_deg;
    edges.angles[edge] = angles;
    if (tangent)
      same.join(face_index.at(f[0]), face_index.at(f[1]));
    else
      sharp.push_back({face_index.at(f[0]), face_index.at(f[1])});
  }
  // A group joined through tangent edges that holds two faces meeting at a sharp edge (a box
  // whose top edges are filleted: the sides join the top through the fillets, and meet one
  // another at the vertical edges) would be a surface with a crease inside, which no curve
  // bounds: its faces stay surfaces of their own.
  std::set<int> creased;
  for (const auto& [a, b] : sharp)
    if (same.find(a) == same.find(b)) creased.insert(same.find(a));
  std::vector<int> tags(polygons.size());
  for (std::size_t t = 0; t < polygons.size(); ++t) {
    const int i = face_index.at(facets.polygon_face[t]);
    tags[t] = creased.count(same.find(i)) ? i : same.find(i);
  }
  return tags;
}

/// The BRep's surfaces and curves in CAD terms: the faces of each surface, the edges between
/// each pair; each curve's dihedral from the exact normals along its edges (the facets'
/// normals are chords' normals: a cylinder's rim would come out at 93 degrees, not 90), its
/// convexity from the facets. Returns the surface of each CAD face.
std::map<int, int> attach_cad_geometry(const std::map<int, std::vector<Index>>& face_triangles, const CadEdges& edges,
                                       GmshGeometry& geom, BRep& b) {
  geom.faces.assign(b.surfaces.size(), {});
  geom.kinds.assign(b.surfaces.size(), {});
  std::map<int, int> surface_of_face;
  for (auto& [face, ts] : face_triangles) {
    const int s = b.polygon_surface[ts.front()];
    surface_of_face[face] = s;
    geom.faces[s].push_back(face);
    geom.kinds[s].push_back(gmsh_c::get_type(2, face));
  }
  for (auto& [edge, f] : edges.faces) {
    const int a = surface_of_face.at(f[0]), c = surface_of_face.at(f[1]);
    if (a != c) geom.edges[{std::min(a, c), std::max(a, c)}].push_back(edge);
  }
  for (auto& k : b.curves) {
    auto it = geom.edges.find({std::min(k.surfaces[0], k.surfaces[1]), std::max(k.surfaces[0], k.surfaces[1])});
    if (it == geom.edges.end()) continue;
    double sum = 0;
    int n = 0;
    for (int edge : it->second)
      if (auto a = edges.angles.find(edge); a != edges.angles.end())
        for (double x : a->second) sum += x, ++n;
    if (n == 0) continue;
    k.dihedral_deg = k.convex ? 180 - sum / n : 180 + sum / n;
  }
  return surface_of_face;
}

/// The axial planes (classify's axial cuts) imprinted on the faces: the part meshed again, its
/// faces first cut by the planes (OpenCASCADE's fragment), so that its facets have edges along
/// every line where a plane meets the boundary and the plane's section of the faceted solid
/// runs along them, exactly (not in a zigzag across the triangles of a curved wall). Its
/// surfaces, curves and vertices are those of b, with the same ids. A failure is kept in
/// b.imprint_problem.
void imprint_axial_planes(const std::string& path, const std::map<std::size_t, Index>& index_of,
                          const gmsh_c::DimTags& surfaces, const std::map<int, int>& surface_of_face,
                          const ModelOptions& model_options, const CadOptions& opt, double diag,
                          const std::shared_ptr<GmshGeometry>& geom, BRep& b) {
  std::vector<BRep::AxialPlane> planes = find_axial_planes(b);
  if (planes.empty()) return;
  std::vector<std::pair<Index, Vec3>> at;  // the CAD vertices' nodes, by point
  for (auto [d, t] : gmsh_c::get_entities(0)) {
    std::vector<std::size_t> nt;
    std::vector<double> xyz;
    gmsh_c::get_nodes(nt, xyz, 0, t, true);
    for (std::size_t n : nt)
      if (auto it = index_of.find(n); it != index_of.end()) at.push_back({it->second, b.points[it->second]});
  }
  std::sort(at.begin(), at.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<Vec3> cad_vertices;
  for (const auto& [i, x] : at) cad_vertices.push_back(x);
  try {
    std::string crash;
    const std::string facets = in_child(
        [&] {
          std::vector<BRep::AxialPlane> p = planes;
          return pack(imprinted_facets(path, geom->model, p, surfaces, cad_vertices, opt, diag), p);
        },
        crash, opt);
    if (!crash.empty()) throw Error("Gmsh/OpenCASCADE crashed imprinting them " + crash);
    Facets f = unpack(facets, planes);
    BRep c = imprinted(path, std::move(f), planes, b, surface_of_face, model_options, diag);
    c.cad = geom;
    b = std::move(c);
  } catch (const Error& e) {
    b.imprint_problem = e.what();
  }
  gmsh_c::model_set_current(geom->model);
}

}  // namespace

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

  const gmsh_c::DimTags surfaces = import_part(path, fail);
  const double diag = mesh_faces(opt, fail);
  std::vector<gmsh_c::DimTags> own;
  for (const auto& f : surfaces) own.push_back({f});
  Facets facets = facets_of(surfaces, own, {}, fail);
  CadEdges edges;
  const std::vector<int> tags = tangent_surface_tags(facets, surfaces, opt, edges);
  BRep b = build_brep(std::move(facets.points), std::move(facets.polygons), path, model_options, true, tags);
  const std::map<int, int> surface_of_face = attach_cad_geometry(facets.face_triangles, edges, *geom, b);
  b.cad = geom;
  drop.armed = false;  // the geometry owns the model now
  imprint_axial_planes(path, facets.index_of, surfaces, surface_of_face, model_options, opt, diag, geom, b);
  return b;
}

}  // namespace funsheet
