// Step 3 (paper Sect. 3, item 1): THex, each tet into 4 hexes (Carey 2002; ops/thex.hpp),
// with the face labels TetGen's markers give (model surfaces on the boundary, cuts inside),
// and for every hex the side of each cut it lies on (decided once, here).
#include <algorithm>
#include <limits>

#include "generate/steps.hpp"
#include "mesh/topology.hpp"
#include "ops/thex.hpp"

namespace funsheet::generate::detail {
namespace {

Vec3 centroid(const HexMesh& m, Index h) {
  Vec3 c{0, 0, 0};
  for (Index v : m.hexes[h]) c += m.nodes[v];
  return c / 8.0;
}

/// A face labelled with a cut lies on it and on the cuts that lie on its faces
/// (CutPolygon::faces_of).
CutFaces cut_faces_from_labels(const HexMesh& m, const FaceLabels& labels, const Plan& plan,
                               const std::map<int, int>& cut_index) {
  std::map<int, CutMask> mask;  // cut id -> the bits of its faces
  for (const CutPolygon& c : plan.cuts) mask[c.faces_of >= 0 ? c.faces_of : c.id] |= CutMask{1} << cut_index.at(c.id);
  CutFaces cf(m.hexes.size());
  for (size_t h = 0; h < m.hexes.size(); ++h)
    for (int k = 0; k < 6; ++k) {
      cf[h][k] = 0;
      const int l = labels[h][k];
      if (!is_cut_label(l)) continue;
      auto it = mask.find(l - kCutLabelBase);
      if (it != mask.end()) cf[h][k] = it->second;
    }
  return cf;
}

/// After pillowing F (r: its result; m: the new mesh): the quads of F move to the outer
/// faces of the new hexes (their side hexes lose them); a new side face at an interior edge
/// (a, b) of F lies on every cut of the faces at its twin edge (a', b') in the side hexes

}  // namespace

CutPlane cut_plane(const CutPolygon& c) {
  Vec3 n{0, 0, 0}, g{0, 0, 0};
  for (size_t i = 0; i < c.points.size(); ++i) {
    const Vec3& a = c.points[i];
    const Vec3& b = c.points[(i + 1) % c.points.size()];
    n += cross(a, b);
    g += a;
  }
  n = norm(c.normal) > 0 ? normalized(c.normal) : normalized(n);
  g = g / static_cast<double>(c.points.size());
  return {n, dot(n, g)};
}

namespace {

/// Distance from p to the polygon (fan-triangulated).
double distance_to_polygon(const Vec3& p, const std::vector<Vec3>& q) {
  double best = std::numeric_limits<double>::infinity();
  auto seg = [&](const Vec3& a, const Vec3& b) {
    const Vec3 e = b - a;
    const double L2 = dot(e, e);
    const double t = L2 > 0 ? std::clamp(dot(p - a, e) / L2, 0.0, 1.0) : 0;
    return norm(a + e * t - p);
  };
  for (size_t k = 1; k + 1 < q.size(); ++k) {
    const Vec3 &a = q[0], &b = q[k], &c = q[k + 1];
    const Vec3 n = cross(b - a, c - a);
    const double L = norm(n);
    if (L > 0) {
      const Vec3 u = n / L;
      const Vec3 x = p - u * dot(p - a, u);  // in the plane
      const bool in = dot(cross(b - a, x - a), n) >= 0 && dot(cross(c - b, x - b), n) >= 0 &&
                      dot(cross(a - c, x - c), n) >= 0;
      if (in) best = std::min(best, std::abs(dot(p - a, u)));
    }
  }
  for (size_t k = 0; k < q.size(); ++k) best = std::min(best, seg(q[k], q[(k + 1) % q.size()]));
  return best;
}

}  // namespace

Working thex_step(const TetMesh& tm, const Plan& plan, const std::string& src) {
  Working w;
  std::vector<CutPlane> planes;
  for (const CutPolygon& c : plan.cuts)  // a planar cut's side: its first polygon's plane
    if (w.cut_index.emplace(c.id, static_cast<int>(planes.size())).second) planes.push_back(cut_plane(c));
  // A curved cut (a curved surface's ruled extension: its polygons on several planes): a
  // hex's side is that of the cut's polygon nearest to it.
  std::vector<std::vector<const CutPolygon*>> curved(planes.size());
  for (const CutPolygon& c : plan.cuts) curved[w.cut_index.at(c.id)].push_back(&c);
  for (size_t k = 0; k < planes.size(); ++k)
    if (std::all_of(curved[k].begin(), curved[k].end(), [&](const CutPolygon* q) {
          const CutPlane pl = cut_plane(*q);
          return norm(pl.n - planes[k].n) <= 1e-9 && std::abs(pl.d - planes[k].d) <= 1e-9;
        }))
      curved[k].clear();  // planar: the first polygon's plane
  if (planes.size() > static_cast<size_t>(kMaxCuts))
    throw Error(src + ": " + std::to_string(planes.size()) + " cuts, more than the " + std::to_string(kMaxCuts) +
                " the generator tracks");
  ThexOptions to;
  to.default_boundary_label = kNoLabel;
  ThexResult th = thex(tm, to);
  w.mesh = std::move(th.mesh);
  w.labels = std::move(th.labels);
  const HexMesh& m = w.mesh;
  {
    Topology t = build_topology(m);
    for (Index f : t.boundary_faces) {
      const HexFace& hf = t.face_hexes[f][0];
      if (w.labels[hf.hex][hf.local] == kNoLabel || is_cut_label(w.labels[hf.hex][hf.local]))
        throw Error(src + ": THex boundary face " + std::to_string(f) + " has no model surface label");
    }
  }
  w.side.assign(m.hexes.size(), std::vector<signed char>(planes.size(), 0));
  for (Index h = 0; h < m.num_hexes(); ++h) {
    Vec3 c = centroid(m, h);
    for (size_t k = 0; k < planes.size(); ++k) {
      CutPlane pl = planes[k];
      double best = std::numeric_limits<double>::infinity();
      for (const CutPolygon* q : curved[k])
        if (double d = distance_to_polygon(c, q->points); d < best) best = d, pl = cut_plane(*q);
      w.side[h][k] = dot(pl.n, c) >= pl.d ? 1 : -1;
    }
  }
  w.cut_faces = cut_faces_from_labels(m, w.labels, plan, w.cut_index);
  return w;
}

}  // namespace funsheet::generate::detail
