#include "ops/tetgen.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

namespace funsheet {

namespace {

const char* tetgen_error_text(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "the input surface self-intersects";
    case 4: return "a very small input feature (tolerance too large?)";
    case 5: return "two very close input facets";
    case 10: return "invalid input";
  }
  return "unknown failure";
}

// Result wire format (child -> parent): int status; then, when status == 0,
// int np, np*3 doubles, int nt, nt*4 ints, int nf, nf*3 ints, nf ints (markers).
struct Writer {
  std::vector<char> buf;
  template <class T>
  void put(const T* p, size_t n) {
    const char* c = reinterpret_cast<const char*>(p);
    buf.insert(buf.end(), c, c + n * sizeof(T));
  }
  void put_int(int v) { put(&v, 1); }
};

struct Reader {
  const std::vector<char>& buf;
  size_t at = 0;
  template <class T>
  bool get(T* p, size_t n) {
    size_t bytes = n * sizeof(T);
    if (at + bytes > buf.size()) return false;
    std::memcpy(p, buf.data() + at, bytes);
    at += bytes;
    return true;
  }
};

void write_all(int fd, const std::vector<char>& b) {
  size_t done = 0;
  while (done < b.size()) {
    ssize_t w = ::write(fd, b.data() + done, b.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;
    done += static_cast<size_t>(w);
  }
}

void serialize(const tetgenio& out, Writer& w) {
  w.put_int(0);
  w.put_int(out.numberofpoints);
  w.put(out.pointlist, 3 * static_cast<size_t>(out.numberofpoints));
  w.put_int(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    w.put(out.tetrahedronlist + static_cast<size_t>(t) * out.numberofcorners, 4);
  int nf = out.trifacelist ? out.numberoftrifaces : 0;
  w.put_int(nf);
  w.put(out.trifacelist, 3 * static_cast<size_t>(nf));
  std::vector<int> markers(nf, 0);
  if (out.trifacemarkerlist) markers.assign(out.trifacemarkerlist, out.trifacemarkerlist + nf);
  w.put(markers.data(), markers.size());
}

/// TetGen died (an assertion or a signal) rather than reporting an error.
struct TetgenCrash : Error {
  using Error::Error;
};

/// Runs `fill_and_run` (which fills a tetgenio and calls tetrahedralize) in a child process.
template <class Run>
TetMesh run_isolated(const char* what, Run run, double time_limit_s) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error(std::string(what) + ": cannot create a pipe for TetGen");
  std::FILE* log = std::tmpfile();  // TetGen's own messages (stdout, and stderr for an assertion)
  std::fflush(stdout);
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    if (log) std::fclose(log);
    throw Error(std::string(what) + ": cannot fork a process for TetGen");
  }
  if (pid == 0) {  // child
    ::close(fds[0]);
    if (time_limit_s > 0) ::alarm(static_cast<unsigned>(std::ceil(time_limit_s)));  // SIGALRM ends it
    if (log) ::dup2(fileno(log), 1);
    if (log) ::dup2(fileno(log), 2);  // and an assertion's message: into the error, not the terminal
    Writer w;
    try {
      tetgenio out;
      run(out);
      serialize(out, w);
    } catch (int code) {
      w.buf.clear();
      w.put_int(code == 0 ? 2 : code);
    } catch (...) {
      w.buf.clear();
      w.put_int(2);
    }
    std::fflush(stdout);
    write_all(fds[1], w.buf);
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::vector<char> buf;
  char chunk[1 << 16];
  for (;;) {
    ssize_t r = ::read(fds[0], chunk, sizeof chunk);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    buf.insert(buf.end(), chunk, chunk + r);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string message;
  if (log) {
    std::rewind(log);
    char line[512];
    while (std::fgets(line, sizeof line, log)) {
      std::string s(line);
      while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
      if (!s.empty() && message.size() < 300) message += (message.empty() ? "" : " ") + s;
    }
    std::fclose(log);
  }
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    throw TetgenCrash(std::string(what) + ": TetGen ran longer than " + std::to_string(static_cast<int>(std::ceil(time_limit_s))) +
                      " s on this input (TetgenOptions::time_limit_s) and was stopped");
  if (WIFSIGNALED(status))
    throw TetgenCrash(std::string(what) + ": TetGen crashed (signal " +
                      std::to_string(WTERMSIG(status)) + ") on this input" +
                      (message.empty() ? "" : ": " + message));
  Reader rd{buf};
  int code = -1;
  if (!rd.get(&code, 1)) throw Error(std::string(what) + ": TetGen ended without a result");
  if (code != 0)
    throw Error(std::string(what) + ": TetGen failed: " + tetgen_error_text(code) +
                (message.empty() ? "" : " (" + message + ")"));
  TetMesh m;
  int np = 0, nt = 0, nf = 0;
  bool ok = rd.get(&np, 1) && np >= 0;
  std::vector<double> xyz(ok ? 3 * static_cast<size_t>(np) : 0);
  ok = ok && rd.get(xyz.data(), xyz.size()) && rd.get(&nt, 1) && nt >= 0;
  if (ok) {
    m.tets.resize(nt);
    ok = rd.get(m.tets.data()->data(), 4 * static_cast<size_t>(nt)) && rd.get(&nf, 1) && nf >= 0;
  }
  if (ok) {
    m.tagged_triangles.resize(nf);
    m.triangle_tags.resize(nf);
    ok = rd.get(m.tagged_triangles.data()->data(), 3 * static_cast<size_t>(nf)) &&
         rd.get(m.triangle_tags.data(), static_cast<size_t>(nf));
  }
  if (!ok) throw Error(std::string(what) + ": truncated result from the TetGen process");
  m.nodes.resize(np);
  for (int i = 0; i < np; ++i) m.nodes[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return m;
}

}  // namespace

TetMesh tetrahedralize_points(const std::vector<Vec3>& points, const TetgenOptions& opt) {
  if (points.size() < 4) throw Error("tetrahedralize: at least 4 points are needed");
  std::string sw = "Q" + opt.switches;
  TetMesh m = run_isolated("tetrahedralize", [&](tetgenio& out) {
    tetgenio in;
    in.firstnumber = 0;
    in.numberofpoints = static_cast<int>(points.size());
    in.pointlist = new REAL[3 * points.size()];
    for (size_t i = 0; i < points.size(); ++i) {
      in.pointlist[3 * i] = points[i].x;
      in.pointlist[3 * i + 1] = points[i].y;
      in.pointlist[3 * i + 2] = points[i].z;
    }
    std::vector<char> s(sw.begin(), sw.end());
    s.push_back(0);
    tetrahedralize(s.data(), &in, &out);
  }, opt.time_limit_s);
  // Point sets carry no surface labels: drop TetGen's hull triangles (all marker 0 or 1).
  m.tagged_triangles.clear();
  m.triangle_tags.clear();
  if (m.tets.empty()) throw Error("tetrahedralize: the points are coplanar (no tetrahedra)");
  return m;
}

namespace {
TetMesh tetrahedralize_plc_once(const Plc& plc, const TetgenOptions& opt);

/// The first of TetGen's output triangles (faces on facets) that is not a face of its
/// tetrahedra, or -1.
long stale_triangle(const TetMesh& m) {
  std::set<std::array<Index, 3>> faces;
  for (const auto& t : m.tets)
    for (int k = 0; k < 4; ++k) {
      std::array<Index, 3> f;
      for (int j = 0, n = 0; j < 4; ++j)
        if (j != k) f[n++] = t[j];
      std::sort(f.begin(), f.end());
      faces.insert(f);
    }
  for (size_t i = 0; i < m.tagged_triangles.size(); ++i) {
    std::array<Index, 3> f{m.tagged_triangles[i][0], m.tagged_triangles[i][1], m.tagged_triangles[i][2]};
    std::sort(f.begin(), f.end());
    if (!faces.count(f)) return static_cast<long>(i);
  }
  return -1;
}

/// How many tetrahedra are flat: |6 volume| <= 1e-12 (longest edge)^3, four points that are
/// coplanar up to rounding (THex would make degenerate hexes of them).
size_t flat_tets(const TetMesh& m) {
  size_t n = 0;
  for (const auto& t : m.tets) {
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]], &d = m.nodes[t[3]];
    double l2 = 0;
    for (const Vec3& e : {b - a, c - a, d - a, c - b, d - b, d - c}) l2 = std::max(l2, dot(e, e));
    const double v6 = std::abs(dot(b - a, cross(c - a, d - a)));
    if (v6 <= 1e-12 * l2 * std::sqrt(l2)) ++n;
  }
  return n;
}

/// tetrahedralize_plc_once, and on a TetGen crash the same PLC under rigid rotations.
TetMesh tetrahedralize_plc_retrying(const Plc& plc, const TetgenOptions& opt);
}  // namespace

TetMesh tetrahedralize_plc(const Plc& plc, const TetgenOptions& opt, std::string* used_switches) {
  // The PLC's points are doubles, so the points of a facet of a rotated model are coplanar
  // only up to rounding, and TetGen (exact predicates) may make flat tetrahedra of four of
  // them (e.g. the corners of a square of a cut). Its mesh optimization then splits such a
  // sliver (splitsliver: a point near the midpoint of its edge, inserted into the edge's star)
  // at any edge that is neither a segment nor on the hull, and TetGen 1.5.0 merges adjacent
  // coplanar facets with the same marker (-p, unless -M or -Y), so the edge between two
  // triangles of one cut is no segment: the point goes into a cut facet's edge without the
  // facet's subfaces being updated. TetGen then lists triangles on the facet that are not
  // faces of its tetrahedra (the tetrahedra there have the square's other diagonal), which
  // THex would leave unlabelled (a cut with a hole). Such a result, or one with a flat
  // tetrahedron, is redone with -M: every facet edge then stays a segment, which splitsliver
  // never splits (and the refinement of a volume bound splits more: more tetrahedra). The
  // first result is kept when the second is not better and its triangles are faces.
  if (used_switches) *used_switches = opt.switches;
  TetMesh m = tetrahedralize_plc_retrying(plc, opt);
  long bad = stale_triangle(m);
  if ((bad < 0 && flat_tets(m) == 0) || !opt.retry_unmerged) {
    if (bad < 0) return m;
  } else {
    TetgenOptions again = opt;
    again.switches = "M" + opt.switches;
    TetMesh m2 = tetrahedralize_plc_retrying(plc, again);
    const long bad2 = stale_triangle(m2);
    if (bad2 < 0 && (flat_tets(m2) == 0 || bad >= 0)) {
      if (used_switches) *used_switches = again.switches;
      return m2;
    }
    if (bad < 0) return m;
    m = std::move(m2);
    bad = bad2;
  }
  const auto& t = m.tagged_triangles[static_cast<size_t>(bad)];
  throw Error("tetrahedralize: TetGen's triangle " + std::to_string(bad) + " (points " + std::to_string(t[0]) +
              ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + ", marker " +
              std::to_string(m.triangle_tags[static_cast<size_t>(bad)]) +
              ") on a facet is not a face of its tetrahedra" + (opt.retry_unmerged ? " (also with -M)" : ""));
}

namespace {
TetMesh tetrahedralize_plc_retrying(const Plc& plc, const TetgenOptions& opt) {
  // TetGen 1.5.0 trips an assertion (finddirection: `nonconvex') on some nearly degenerate
  // inputs, e.g. a rotated box whose faces are planar only up to rounding. The same PLC
  // turned by a rigid rotation usually goes through: up to three fixed rotations about its
  // centroid are tried, then the result is turned back, its input points restored exactly
  // (TetGen keeps them first, in order) and only its Steiner points rotated back.
  try {
    return tetrahedralize_plc_once(plc, opt);
  } catch (const TetgenCrash& first) {
    if (!opt.retry_rotated) throw;
    Vec3 c{0, 0, 0};
    for (const Vec3& p : plc.points) c += p / static_cast<double>(plc.points.size());
    for (int k = 1; k <= 3; ++k) {
      // Rotation by the angle 0.3 k about the axis (1, 2k, 3): fixed, so runs repeat. (A tet
      // valid in the turned frame and flat in the original one is caught by THex's check.)
      const Vec3 a = normalized(Vec3{1.0, 2.0 * k, 3.0});
      const double t = 0.3 * k, co = std::cos(t), si = std::sin(t);
      auto rot = [&](const Vec3& v, double sgn) {  // Rodrigues' formula, sgn -1: the inverse
        const double s2 = sgn * si;
        return v * co + cross(a, v) * s2 + a * (dot(a, v) * (1 - co));
      };
      Plc turned = plc;
      for (Vec3& p : turned.points) p = rot(p - c, 1) + c;
      try {
        TetMesh m = tetrahedralize_plc_once(turned, opt);
        for (size_t i = 0; i < m.nodes.size(); ++i)
          m.nodes[i] = i < plc.points.size() ? plc.points[i] : rot(m.nodes[i] - c, -1) + c;
        return m;
      } catch (const TetgenCrash&) {
      }
    }
    throw Error(std::string(first.what()) + " (and after three rigid rotations of it)");
  }
}

TetMesh tetrahedralize_plc_once(const Plc& plc, const TetgenOptions& opt) {
  if (plc.points.size() < 4 || plc.facets.size() < 4)
    throw Error("tetrahedralize: a PLC needs at least 4 points and 4 facets");
  if (!plc.facet_markers.empty() && plc.facet_markers.size() != plc.facets.size())
    throw Error("tetrahedralize: facet_markers must have one marker per facet");
  for (size_t f = 0; f < plc.facets.size(); ++f) {
    if (plc.facets[f].size() < 3)
      throw Error("tetrahedralize: facet " + std::to_string(f) + " has fewer than 3 points");
    for (Index v : plc.facets[f])
      if (v < 0 || v >= static_cast<Index>(plc.points.size()))
        throw Error("tetrahedralize: facet " + std::to_string(f) + " refers to point " +
                    std::to_string(v) + " (out of range)");
  }
  std::string sw = "pQ" + opt.switches;
  TetMesh m = run_isolated("tetrahedralize", [&](tetgenio& out) {
    tetgenio in;
    in.firstnumber = 0;
    in.numberofpoints = static_cast<int>(plc.points.size());
    in.pointlist = new REAL[3 * plc.points.size()];
    for (size_t i = 0; i < plc.points.size(); ++i) {
      in.pointlist[3 * i] = plc.points[i].x;
      in.pointlist[3 * i + 1] = plc.points[i].y;
      in.pointlist[3 * i + 2] = plc.points[i].z;
    }
    in.numberoffacets = static_cast<int>(plc.facets.size());
    in.facetlist = new tetgenio::facet[plc.facets.size()];
    in.facetmarkerlist = new int[plc.facets.size()];
    for (size_t f = 0; f < plc.facets.size(); ++f) {
      tetgenio::facet& fc = in.facetlist[f];
      fc.numberofpolygons = 1;
      fc.polygonlist = new tetgenio::polygon[1];
      fc.numberofholes = 0;
      fc.holelist = nullptr;
      tetgenio::polygon& p = fc.polygonlist[0];
      p.numberofvertices = static_cast<int>(plc.facets[f].size());
      p.vertexlist = new int[plc.facets[f].size()];
      for (size_t k = 0; k < plc.facets[f].size(); ++k) p.vertexlist[k] = plc.facets[f][k];
      in.facetmarkerlist[f] = plc.facet_markers.empty() ? 0 : plc.facet_markers[f];
    }
    std::vector<char> s(sw.begin(), sw.end());
    s.push_back(0);
    tetrahedralize(s.data(), &in, &out);
  }, opt.time_limit_s);
  if (m.tets.empty()) throw Error("tetrahedralize: TetGen produced no tetrahedra");
  return m;
}
}  // namespace

}  // namespace funsheet
