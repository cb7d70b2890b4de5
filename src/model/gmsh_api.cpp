// Gmsh's C API loaded at run time (gmsh_api.hpp says why).
#include "model/gmsh_api.hpp"

#include <dlfcn.h>
#include <gmshc.h>

#include <cstdlib>

#include "mesh/hex_mesh.hpp"

namespace funsheet::gmsh_c {
namespace {

/// Every entry point funsheet resolves.
#define FUNSHEET_GMSH_FUNCTIONS(X) \
  X(gmshFree) \
  X(gmshInitialize) \
  X(gmshFinalize) \
  X(gmshOptionSetNumber) \
  X(gmshModelAdd) \
  X(gmshModelSetCurrent) \
  X(gmshModelRemove) \
  X(gmshModelOccImportShapes) \
  X(gmshModelOccSynchronize) \
  X(gmshModelOccRemove) \
  X(gmshModelOccAddPoint) \
  X(gmshModelOccAddLine) \
  X(gmshModelOccAddCurveLoop) \
  X(gmshModelOccAddPlaneSurface) \
  X(gmshModelOccFragment) \
  X(gmshModelGetEntities) \
  X(gmshModelGetBoundary) \
  X(gmshModelGetBoundingBox) \
  X(gmshModelMeshGenerate) \
  X(gmshModelMeshGetNodes) \
  X(gmshModelMeshGetElementsByType) \
  X(gmshModelGetAdjacencies) \
  X(gmshModelGetParametrizationBounds) \
  X(gmshModelReparametrizeOnSurface) \
  X(gmshModelGetNormal) \
  X(gmshModelGetValue) \
  X(gmshModelGetClosestPoint) \
  X(gmshModelIsInside) \
  X(gmshModelGetType) \
  X(gmshLoggerGetLastError)

/// The entry points, resolved once; each pointer has the type of its gmshc.h prototype.
struct Api {
#define FUNSHEET_GMSH(name) decltype(&::name) name = nullptr;
  FUNSHEET_GMSH_FUNCTIONS(FUNSHEET_GMSH)
#undef FUNSHEET_GMSH
};

Api& api() {
  static Api a;
  return a;
}

template <class F>
void resolve(void* lib, F& f, const char* name) {
  f = reinterpret_cast<F>(::dlsym(lib, name));
  if (!f) throw Error(std::string("Gmsh's library has no ") + name + " (Gmsh 4.8 is required)");
}

/// Throws Error with Gmsh's last error when ierr is set.
void check(int ierr, const char* what) {
  if (!ierr) return;
  std::string msg;
  char* e = nullptr;
  int ierr2 = 0;
  api().gmshLoggerGetLastError(&e, &ierr2);
  if (e) {
    msg = e;
    api().gmshFree(e);
  }
  throw Error(std::string(what) + (msg.empty() ? "" : ": " + msg));
}

template <class T>
std::vector<T> take(T* p, std::size_t n) {
  std::vector<T> v(p, p + n);
  if (p) api().gmshFree(p);
  return v;
}

std::vector<int> flat(const DimTags& dim_tags) {
  std::vector<int> v;
  for (auto [d, t] : dim_tags) v.push_back(d), v.push_back(t);
  return v;
}

DimTags pairs(int* p, std::size_t n) {
  std::vector<int> v = take(p, n);
  DimTags out;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) out.push_back({v[i], v[i + 1]});
  return out;
}

}  // namespace

void ensure_loaded() {
  static bool loaded = false;
  if (loaded) return;
  void* lib = nullptr;
  for (const char* name : {"libgmsh.so.4.8", "libgmsh.so"}) {
    lib = ::dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (lib) break;
  }
  if (!lib)
    throw Error(std::string("CAD files need Gmsh 4.8's library (Debian's libgmsh4.8, installed by "
                            "scripts/install-deps): ") +
                ::dlerror());
  Api& a = api();
#define FUNSHEET_GMSH(name) resolve(lib, a.name, #name);
  FUNSHEET_GMSH_FUNCTIONS(FUNSHEET_GMSH)
#undef FUNSHEET_GMSH
  int ierr = 0;
  a.gmshInitialize(0, nullptr, 0, &ierr);
  check(ierr, "Gmsh did not initialize");
  set_number("General.Terminal", 0);
  set_number("General.Verbosity", 0);
  // One thread: an error inside Gmsh's OpenMP meshing loop (a malformed face) escapes the
  // parallel region and terminates the process; in one thread it comes back as an error.
  set_number("General.NumThreads", 1);
  set_number("Mesh.MaxNumThreads1D", 1);
  set_number("Mesh.MaxNumThreads2D", 1);
  // Finalized before the libraries' own static objects go (registered after they were).
  std::atexit([] {
    int e = 0;
    api().gmshFinalize(&e);
  });
  loaded = true;
}

void set_number(const std::string& option, double value) {
  int ierr = 0;
  api().gmshOptionSetNumber(option.c_str(), value, &ierr);
  check(ierr, "Gmsh option");
}

void model_add(const std::string& name) {
  int ierr = 0;
  api().gmshModelAdd(name.c_str(), &ierr);
  check(ierr, "Gmsh model");
}

void model_set_current(const std::string& name) {
  int ierr = 0;
  api().gmshModelSetCurrent(name.c_str(), &ierr);
  check(ierr, "Gmsh model");
}

void model_remove() {
  int ierr = 0;
  api().gmshModelRemove(&ierr);
  check(ierr, "Gmsh model");
}

DimTags occ_import_shapes(const std::string& path, bool highest_dim_only) {
  int ierr = 0, *out = nullptr;
  std::size_t n = 0;
  api().gmshModelOccImportShapes(path.c_str(), &out, &n, highest_dim_only, "", &ierr);
  DimTags r = pairs(out, n);
  check(ierr, "OpenCASCADE import");
  return r;
}

void occ_synchronize() {
  int ierr = 0;
  api().gmshModelOccSynchronize(&ierr);
  check(ierr, "OpenCASCADE synchronize");
}

void occ_remove(const DimTags& dim_tags, bool recursive) {
  std::vector<int> in = flat(dim_tags);
  int ierr = 0;
  api().gmshModelOccRemove(in.data(), in.size(), recursive, &ierr);
  check(ierr, "OpenCASCADE remove");
}

int occ_add_plane_polygon(const std::vector<std::array<double, 3>>& corners) {
  int ierr = 0;
  std::vector<int> points, lines;
  for (const auto& c : corners) {
    points.push_back(api().gmshModelOccAddPoint(c[0], c[1], c[2], 0, -1, &ierr));
    check(ierr, "OpenCASCADE point");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    lines.push_back(api().gmshModelOccAddLine(points[i], points[(i + 1) % points.size()], -1, &ierr));
    check(ierr, "OpenCASCADE line");
  }
  int loop = api().gmshModelOccAddCurveLoop(lines.data(), lines.size(), -1, &ierr);
  check(ierr, "OpenCASCADE curve loop");
  const int face = api().gmshModelOccAddPlaneSurface(&loop, 1, -1, &ierr);
  check(ierr, "OpenCASCADE plane surface");
  return face;
}

DimTags occ_fragment(const DimTags& objects, const DimTags& tools, std::vector<DimTags>& children) {
  std::vector<int> o = flat(objects), t = flat(tools);
  int ierr = 0, *out = nullptr, **map = nullptr;
  std::size_t n = 0, *map_n = nullptr, map_nn = 0;
  api().gmshModelOccFragment(o.data(), o.size(), t.data(), t.size(), &out, &n, &map, &map_n, &map_nn, -1, 1, 1,
                             &ierr);
  DimTags r = pairs(out, n);
  children.clear();
  for (std::size_t i = 0; i < map_nn; ++i) children.push_back(pairs(map[i], map_n ? map_n[i] : 0));
  if (map) api().gmshFree(map);
  if (map_n) api().gmshFree(map_n);
  check(ierr, "OpenCASCADE fragment");
  return r;
}

DimTags get_entities(int dim) {
  int ierr = 0, *out = nullptr;
  std::size_t n = 0;
  api().gmshModelGetEntities(&out, &n, dim, &ierr);
  DimTags r = pairs(out, n);
  check(ierr, "Gmsh entities");
  return r;
}

DimTags get_boundary(const DimTags& dim_tags, bool combined, bool oriented, bool recursive) {
  std::vector<int> in = flat(dim_tags);
  int ierr = 0, *out = nullptr;
  std::size_t n = 0;
  api().gmshModelGetBoundary(in.data(), in.size(), &out, &n, combined, oriented, recursive, &ierr);
  DimTags r = pairs(out, n);
  check(ierr, "Gmsh boundary");
  return r;
}

std::vector<double> get_bounding_box(int dim, int tag) {
  std::vector<double> b(6, 0);
  int ierr = 0;
  api().gmshModelGetBoundingBox(dim, tag, &b[0], &b[1], &b[2], &b[3], &b[4], &b[5], &ierr);
  check(ierr, "Gmsh bounding box");
  return b;
}

void mesh_generate(int dim) {
  int ierr = 0;
  api().gmshModelMeshGenerate(dim, &ierr);
  check(ierr, "Gmsh meshing");
}

void get_nodes(std::vector<std::size_t>& tags, std::vector<double>& coords, int dim, int tag, bool include_boundary) {
  std::size_t *t = nullptr, nt = 0, nc = 0, np = 0;
  double *c = nullptr, *p = nullptr;
  int ierr = 0;
  api().gmshModelMeshGetNodes(&t, &nt, &c, &nc, &p, &np, dim, tag, include_boundary, 0, &ierr);
  tags = take(t, nt);
  coords = take(c, nc);
  take(p, np);
  check(ierr, "Gmsh nodes");
}

void get_elements_by_type(int type, int tag, std::vector<std::size_t>& elements, std::vector<std::size_t>& nodes) {
  std::size_t *e = nullptr, ne = 0, *n = nullptr, nn = 0;
  int ierr = 0;
  api().gmshModelMeshGetElementsByType(type, &e, &ne, &n, &nn, tag, 0, 1, &ierr);
  elements = take(e, ne);
  nodes = take(n, nn);
  check(ierr, "Gmsh elements");
}

void get_adjacencies(int dim, int tag, std::vector<int>& upward, std::vector<int>& downward) {
  int *u = nullptr, *d = nullptr, ierr = 0;
  std::size_t nu = 0, nd = 0;
  api().gmshModelGetAdjacencies(dim, tag, &u, &nu, &d, &nd, &ierr);
  upward = take(u, nu);
  downward = take(d, nd);
  check(ierr, "Gmsh adjacencies");
}

void get_parametrization_bounds(int dim, int tag, std::vector<double>& lo, std::vector<double>& hi) {
  double *a = nullptr, *b = nullptr;
  std::size_t na = 0, nb = 0;
  int ierr = 0;
  api().gmshModelGetParametrizationBounds(dim, tag, &a, &na, &b, &nb, &ierr);
  lo = take(a, na);
  hi = take(b, nb);
  check(ierr, "Gmsh parametrization");
}

std::vector<double> reparametrize_on_surface(int dim, int tag, const std::vector<double>& t, int surface) {
  std::vector<double> in = t;
  double* out = nullptr;
  std::size_t n = 0;
  int ierr = 0;
  api().gmshModelReparametrizeOnSurface(dim, tag, in.data(), in.size(), surface, &out, &n, 0, &ierr);
  std::vector<double> r = take(out, n);
  check(ierr, "Gmsh reparametrization");
  return r;
}

std::vector<double> get_normal(int surface, const std::vector<double>& uv) {
  std::vector<double> in = uv;
  double* out = nullptr;
  std::size_t n = 0;
  int ierr = 0;
  api().gmshModelGetNormal(surface, in.data(), in.size(), &out, &n, &ierr);
  std::vector<double> r = take(out, n);
  check(ierr, "Gmsh normal");
  return r;
}

std::vector<double> get_value(int dim, int tag, const std::vector<double>& params) {
  std::vector<double> in = params;
  double* out = nullptr;
  std::size_t n = 0;
  int ierr = 0;
  api().gmshModelGetValue(dim, tag, in.data(), in.size(), &out, &n, &ierr);
  std::vector<double> r = take(out, n);
  check(ierr, "Gmsh value");
  return r;
}

std::vector<double> get_closest_point(int dim, int tag, const std::vector<double>& xyz) {
  std::vector<double> in = xyz;
  double *c = nullptr, *p = nullptr;
  std::size_t nc = 0, np = 0;
  int ierr = 0;
  api().gmshModelGetClosestPoint(dim, tag, in.data(), in.size(), &c, &nc, &p, &np, &ierr);
  std::vector<double> r = take(c, nc);
  take(p, np);
  check(ierr, "Gmsh closest point");
  return r;
}

int is_inside(int dim, int tag, const std::vector<double>& params) {
  std::vector<double> in = params;
  int ierr = 0;
  const int r = api().gmshModelIsInside(dim, tag, in.data(), in.size(), &ierr);
  check(ierr, "Gmsh inside test");
  return r;
}

std::string get_type(int dim, int tag) {
  char* s = nullptr;
  int ierr = 0;
  api().gmshModelGetType(dim, tag, &s, &ierr);
  std::string r = s ? s : "";
  if (s) api().gmshFree(s);
  check(ierr, "Gmsh type");
  return r;
}

}  // namespace funsheet::gmsh_c
