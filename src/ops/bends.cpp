#include "ops/bends.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>

#include "mesh/topology.hpp"
#include "model/brep.hpp"
#include "ops/node_entities.hpp"
#include "ops/projection.hpp"

namespace funsheet {
namespace {

/// A model curve's polyline with its arc length and its turning (radians) at each point.
struct Polyline {
  std::vector<Vec3> p;  // closed: p.front() == p.back()
  std::vector<double> s, turn;
  bool closed = false;
  bool cornered = false;  // it has a straight stretch (see polyline())
  double length() const { return s.back(); }
};

Polyline polyline(const BRep& model, const BRep::Curve& c) {
  Polyline L;
  for (Index i : c.points) L.p.push_back(model.points[i]);
  L.closed = c.vertices[0] < 0;
  L.s.assign(L.p.size(), 0);
  for (size_t i = 1; i < L.p.size(); ++i) L.s[i] = L.s[i - 1] + norm(L.p[i] - L.p[i - 1]);
  L.turn.assign(L.p.size(), 0);
  const size_t n = L.p.size();
  for (size_t i = 0; i < n; ++i) {
    if (!L.closed && (i == 0 || i + 1 == n)) continue;
    if (L.closed && i + 1 == n) continue;  // the repeated first point
    const Vec3 a = L.p[i == 0 ? n - 2 : i - 1], b = L.p[i], c2 = L.p[i + 1];
    const Vec3 d0 = b - a, d1 = c2 - b;
    const double l = norm(d0) * norm(d1);
    if (l > 0) L.turn[i] = std::acos(std::clamp(dot(d0, d1) / l, -1.0, 1.0));
  }
  if (L.closed) L.turn[n - 1] = L.turn[0];
  // Cornered: a stretch of segments joined at points that turn less than a degree is longer
  // than a sixth of the curve (a rounded rectangle's sides, a slot's; not a faceted circle's
  // chords, which turn 360 / n degrees at each point). Round a closed curve twice, so that a
  // stretch through its first point counts whole.
  double stretch = 0;
  const size_t segments = n - 1, laps = L.closed ? 2 : 1;
  for (size_t k = 0; k < laps * segments; ++k) {
    const size_t i = k % segments + 1;  // segment (i - 1, i), ended by point i
    stretch += L.s[i] - L.s[i - 1];
    L.cornered |= stretch > L.length() / 6;
    if (L.turn[i] * 180 / std::numbers::pi >= 1) stretch = 0;
  }
  return L;
}

/// Arc length of the point of L nearest to x, and its distance.
std::pair<double, double> locate(const Polyline& L, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity(), at = 0;
  for (size_t i = 0; i + 1 < L.p.size(); ++i) {
    const Vec3 e = L.p[i + 1] - L.p[i];
    const double e2 = dot(e, e);
    const double t = e2 > 0 ? std::clamp(dot(x - L.p[i], e) / e2, 0.0, 1.0) : 0;
    const double d = norm(L.p[i] + e * t - x);
    if (d < best) best = d, at = L.s[i] + t * (L.s[i + 1] - L.s[i]);
  }
  return {at, best};
}

/// A part of a polyline: its length, its turning at the points strictly inside it, and the
/// point (with its distance from the part's start) where half of that turning is reached.
struct Span {
  double length = 0, turning = 0, half_at = 0;
  Vec3 half_point{};
};

/// The part of L that runs len from arc length s0, forward or backward (round a closed curve).

Span span_along(const Polyline& L, double s0, double len, bool forward) {
  const double total = L.length();
  std::vector<std::pair<double, size_t>> inside;  // (distance from s0, point)
  const size_t n = L.closed ? L.p.size() - 1 : L.p.size();
  for (size_t i = 0; i < n; ++i) {
    double d = forward ? L.s[i] - s0 : s0 - L.s[i];
    if (L.closed && d < 0) d += total;
    if (d > 1e-12 * total && d < len - 1e-12 * total) inside.push_back({d, i});
  }
  std::sort(inside.begin(), inside.end());
  Span S;
  S.length = len;
  for (auto [d, i] : inside) S.turning += L.turn[i];
  double acc = 0;
  for (auto [d, i] : inside) {
    acc += L.turn[i];
    if (acc >= S.turning / 2) {
      S.half_at = d, S.half_point = L.p[i];
      break;
    }
  }
  return S;
}

/// The part of L between arc lengths s0 and s1 (on a closed curve the shorter way round).
Span span(const Polyline& L, double s0, double s1) {
  bool forward = s1 >= s0;
  double len = std::abs(s1 - s0);
  if (L.closed && len > L.length() / 2) forward = !forward, len = L.length() - len;
  return span_along(L, s0, len, forward);
}

using CurvePolylines = std::map<std::array<int, 2>, std::vector<Polyline>>;

/// The model's curves' polylines, by their sorted surface pair.
CurvePolylines curve_polylines(const BRep& model) {
  CurvePolylines out;
  for (const BRep::Curve& c : model.curves)
    if (c.points.size() >= 2)
      out[{std::min(c.surfaces[0], c.surfaces[1]), std::max(c.surfaces[0], c.surfaces[1])}].push_back(polyline(model, c));
  return out;
}

constexpr double kDeg = 180 / std::numbers::pi;

/// Whether a node is beside a bend (the rule's pattern): S, the span from it along one of its
/// edges, turns at least min_turning_deg with half of it within near_end of the node, while O,
/// the span of its other edge, turns less than straight_deg.
bool beside_bend(const Span& S, const Span& O, const BendOptions& o) {
  return S.turning * kDeg >= o.min_turning_deg && S.length > 0 && S.half_at <= o.near_end * S.length &&
         O.turning * kDeg < o.straight_deg;
}

}  // namespace

/// The block edges along the model's curves: boundary edges between faces of two surfaces
/// whose curve the model and the targets have, with the polylines of those curves.
struct BendGuard::CurveEdges {
  struct Edge {
    Index a, b;
    std::array<int, 2> key;  // sorted surface pair
  };
  CurvePolylines curves;
  std::vector<Edge> edges;
  std::vector<std::vector<int>> at;  // per node, its edges along curves
  std::vector<std::vector<int>> entity;

  CurveEdges(const HexMesh& mesh, const FaceLabels& labels, const BRep& model, const Projector& targets) {
    at.resize(mesh.nodes.size());
    if (labels.empty() || model.curves.empty()) return;
    const Topology topo = build_topology(mesh, false);
    entity = node_surface_labels(mesh, topo, labels);
    curves = curve_polylines(model);
    std::vector<std::array<int, 2>> edge_surfaces(topo.num_edges(), {kNoLabel, kNoLabel});
    std::vector<char> mixed(topo.num_edges(), 0);
    for (Index f : topo.boundary_faces) {
      const HexFace& q = topo.face_hexes[f][0];
      const int l = labels[q.hex][q.local];
      if (l < 0 || l >= kCutLabelBase) continue;
      const auto& fn = topo.faces[f];
      for (int i = 0; i < 4; ++i) {
        const Index e = find_edge(mesh, topo, fn[i], fn[(i + 1) % 4]);
        auto& es = edge_surfaces[e];
        if (es[0] == kNoLabel || es[0] == l) es[0] = l;
        else if (es[1] == kNoLabel || es[1] == l) es[1] = l;
        else mixed[e] = 1;  // faces of three surfaces at one edge: no curve's
      }
    }
    for (Index e = 0; e < topo.num_edges(); ++e) {
      const auto es = edge_surfaces[e];
      if (mixed[e] || es[1] == kNoLabel) continue;
      const std::array<int, 2> key{std::min(es[0], es[1]), std::max(es[0], es[1])};
      if (!curves.count(key) || !targets.has_curve(key[0], key[1])) continue;
      at[topo.edges[e][0]].push_back(static_cast<int>(edges.size()));
      at[topo.edges[e][1]].push_back(static_cast<int>(edges.size()));
      edges.push_back({topo.edges[e][0], topo.edges[e][1], key});
    }
  }

  /// Whether node p lies on one curve with two edges along it: that curve's key.
  bool on_curve(Index p, std::array<int, 2>& key) const {
    if (entity.empty() || entity_dimension(entity[p]) != 1 || at[p].size() != 2) return false;
    key = edges[at[p][0]].key;
    return edges[at[p][1]].key == key && std::array<int, 2>{entity[p][0], entity[p][1]} == key;
  }
  /// Whether a curve of `key` has a straight stretch (Polyline::cornered).
  bool cornered(const std::array<int, 2>& key) const {
    const auto& ls = curves.at(key);
    return std::any_of(ls.begin(), ls.end(), [](const Polyline& L) { return L.cornered; });
  }
  /// The span between x and y on the polyline of `key` nearest to both.
  Span span_of(const std::array<int, 2>& key, const Vec3& x, const Vec3& y) const {
    const Polyline* best = nullptr;
    double bd = std::numeric_limits<double>::infinity(), sx = 0, sy = 0;
    for (const Polyline& L : curves.at(key)) {
      auto [ax, dx] = locate(L, x);
      auto [ay, dy] = locate(L, y);
      if (dx + dy < bd) bd = dx + dy, best = &L, sx = ax, sy = ay;
    }
    return span(*best, sx, sy);
  }
  Index far_end(int e, Index p) const { return edges[e].a == p ? edges[e].b : edges[e].a; }
  /// The spans of curve node v's two edges along the curve of `key`, with v at `at`.
  std::array<Span, 2> spans_at(const HexMesh& mesh, Index v, const std::array<int, 2>& key, const Vec3& at) const {
    return {span_of(key, at, mesh.nodes[far_end(this->at[v][0], v)]), span_of(key, at, mesh.nodes[far_end(this->at[v][1], v)])};
  }
};

BendGuard::BendGuard(const HexMesh& mesh, const FaceLabels& labels, const BRep& model, const Projector& targets,
                     const BendOptions& options)
    : edges_(std::make_shared<const CurveEdges>(mesh, labels, model, targets)), targets_(&targets), options_(options) {}

bool BendGuard::beside_bend(const HexMesh& mesh, Index v, const Vec3& at) const {
  std::array<int, 2> key;
  if (!edges_->on_curve(v, key)) return false;
  const auto [S0, S1] = edges_->spans_at(mesh, v, key, at);
  return funsheet::beside_bend(S0, S1, options_) || funsheet::beside_bend(S1, S0, options_);
}

bool BendGuard::off_bend(const HexMesh& mesh, Index v, const Vec3& at) const {
  std::array<int, 2> key;
  if (!edges_->on_curve(v, key) || !edges_->cornered(key)) return false;
  const auto [S0, S1] = edges_->spans_at(mesh, v, key, at);
  auto one = [&](const Span& S, const Span& O) {
    return S.turning * kDeg >= options_.min_turning_deg && S.length > 0 && S.half_at <= options_.near_end * S.length &&
           O.turning < S.turning / 2;
  };
  return one(S0, S1) || one(S1, S0);
}

bool BendGuard::allows(const HexMesh& mesh, Index v, const Vec3& from) const {
  return !off_bend(mesh, v, mesh.nodes[v]) || off_bend(mesh, v, from);
}

std::vector<BendMove> BendGuard::move_nodes_into_bends(HexMesh& mesh) const {
  std::vector<BendMove> moves;
  const CurveEdges& C = *edges_;
  const BendOptions& options = options_;
  for (int round = 0; round < 4; ++round) {
    bool any = false;
    for (Index p = 0; p < mesh.num_nodes(); ++p) {
      std::array<int, 2> key;
      if (!C.on_curve(p, key)) continue;
      for (int side = 0; side < 2; ++side) {
        // q: the far end of the edge whose bend p may move into; r: that of p's other edge.
        const Index q = C.far_end(C.at[p][side], p), r = C.far_end(C.at[p][1 - side], p);
        const Vec3 xp = mesh.nodes[p];
        const Span S = C.span_of(key, xp, mesh.nodes[q]), O = C.span_of(key, xp, mesh.nodes[r]);
        if (!funsheet::beside_bend(S, O, options)) continue;
        const Vec3 x = targets_->project_to_curve(key[0], key[1], S.half_point);
        const Span S1 = C.span_of(key, x, mesh.nodes[q]), O1 = C.span_of(key, x, mesh.nodes[r]);
        if (std::max(S1.turning, O1.turning) >= std::max(S.turning, O.turning) - 1e-9) continue;
        mesh.nodes[p] = x;
        moves.push_back({p, xp, x, S.turning * kDeg});
        any = true;
        break;
      }
    }
    if (!any) break;
  }
  return moves;
}

struct BendPlacement::Curves {
  CurvePolylines by_key;
};

BendPlacement::BendPlacement(const BRep& model, const BendOptions& options)
    : curves_(std::make_shared<const Curves>(Curves{curve_polylines(model)})), options_(options) {}

std::optional<Vec3> BendPlacement::bend_of_run(int s0, int s1, std::span<const Vec3> run) const {
  auto it = curves_->by_key.find({std::min(s0, s1), std::max(s0, s1)});
  if (it == curves_->by_key.end() || run.size() < 2) return std::nullopt;
  // The curve of the pair nearest to the run, and the run's arc lengths on it.
  const Polyline* L = nullptr;
  std::vector<double> at;
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& P : it->second) {
    std::vector<double> a;
    double d = 0;
    for (const Vec3& x : run) {
      auto [s, dist] = locate(P, x);
      a.push_back(s);
      d += dist;
    }
    if (d < best) best = d, L = &P, at = std::move(a);
  }
  if (!L->cornered) return std::nullopt;  // a circle: the mean
  std::sort(at.begin(), at.end());
  // The run's extent: from its first to its last point; on a closed curve, the complement of
  // the largest gap between consecutive points (the way round that the run does not cover).
  double from = at.front(), len = at.back() - at.front();
  if (L->closed) {
    double gap = L->length() - len;  // from the last point round to the first
    for (size_t i = 0; i + 1 < at.size(); ++i)
      if (at[i + 1] - at[i] > gap) gap = at[i + 1] - at[i], from = at[i + 1], len = L->length() - gap;
  }
  const Span S = span_along(*L, from, len, true);
  if (S.turning * kDeg < options_.min_turning_deg) return std::nullopt;
  return S.half_point;
}

std::vector<BendMove> move_nodes_into_bends(HexMesh& mesh, const FaceLabels& labels, const BRep& model,
                                            const Projector& targets, const BendOptions& options) {
  return BendGuard(mesh, labels, model, targets, options).move_nodes_into_bends(mesh);
}

}  // namespace funsheet
