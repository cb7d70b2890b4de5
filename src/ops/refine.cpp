#include "ops/refine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <string>
#include <tuple>

#include "dual/sheets.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "ops/node_entities.hpp"
#include "ops/projection.hpp"

namespace funsheet {

namespace {

// A lattice point of a hex is identified, independently of the hex, by its trilinear weights
// on the global nodes as reduced fractions, zero on the corners it does not depend on: a point
// on an edge depends on 2 nodes, on a face on 4, inside on 8. Two hexes sharing a face split
// it alike, so they give its points the same weights, hence the same key: the refinement
// conforms.
using Weight = std::tuple<Index, long, long>;  // node, numerator, denominator
using Key = std::array<Weight, 4>;

void check_count(int n) {
  if (n < 1) throw Error("refine: k must be >= 1 (got " + std::to_string(n) + ")");
  if (n > 64) throw Error("refine: k = " + std::to_string(n) + " is too large (at most 64)");
}

// Index of sub-hex (i, j, l) of a hex split into n, and the lattice node at (i, j, l).
struct Lattice {
  std::array<int, 3> n;
  Index first;  // first sub-hex of the block
  const HexMesh* mesh;
  Index node(int i, int j, int l) const {
    const int q[3] = {i, j, l};
    int s[3], c[3];
    for (int a = 0; a < 3; ++a) {
      s[a] = std::min(q[a], n[a] - 1);
      c[a] = q[a] - s[a];
    }
    const Index sub = first + (static_cast<Index>(s[2]) * n[1] + s[1]) * n[0] + s[0];
    for (int k = 0; k < 8; ++k)
      if (ref::kCorner[k][0] == c[0] && ref::kCorner[k][1] == c[1] && ref::kCorner[k][2] == c[2])
        return mesh->hexes[sub][k];
    return kNone;
  }
};

}  // namespace

Refined refine(const HexMesh& mesh, const FaceLabels& labels, int k) {
  check_count(k);
  return refine(mesh, labels, Divisions(mesh.hexes.size(), {k, k, k}));
}

Refined refine(const HexMesh& mesh, const FaceLabels& labels, const Divisions& d) {
  if (d.size() != mesh.hexes.size())
    throw Error("refine: " + std::to_string(d.size()) + " division counts for " +
                std::to_string(mesh.hexes.size()) + " hexes");
  if (!labels.empty()) require_labels_match(mesh, labels, "refine");
  size_t total = 0;
  for (const auto& n : d) {
    for (int a = 0; a < 3; ++a) check_count(n[a]);
    total += static_cast<size_t>(n[0]) * n[1] * n[2];
  }
  Refined r;
  r.mesh.nodes = mesh.nodes;  // corners keep their ids
  r.mesh.hexes.reserve(total);
  r.parent.reserve(total);
  if (!labels.empty()) r.labels.reserve(total);
  std::map<Key, Index> shared;  // edge and face points

  std::vector<Index> lattice;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    const Hex& x = mesh.hexes[h];
    const auto [n0, n1, n2] = d[h];
    const long den = static_cast<long>(n0) * n1 * n2;
    lattice.assign(static_cast<size_t>(n0 + 1) * (n1 + 1) * (n2 + 1), kNone);
    auto at = [&](int i, int j, int l) -> Index& { return lattice[(l * (n1 + 1) + j) * (n0 + 1) + i]; };
    for (int l = 0; l <= n2; ++l)
      for (int j = 0; j <= n1; ++j)
        for (int i = 0; i <= n0; ++i) {
          const int q[3] = {i, j, l};
          // Weight of corner c: product over axes a of q[a] (corner coordinate 1) or n[a] - q[a].
          std::array<Weight, 8> w;
          w.fill({std::numeric_limits<Index>::max(), 0, 1});  // unused slots sort last
          int nz = 0;
          Vec3 p{0, 0, 0};
          for (int c = 0; c < 8; ++c) {
            long wc = 1;
            for (int a = 0; a < 3; ++a) wc *= ref::kCorner[c][a] ? q[a] : d[h][a] - q[a];
            if (wc == 0) continue;
            const long g = std::gcd(wc, den);
            w[nz++] = {x[c], wc / g, den / g};
            p += mesh.nodes[x[c]] * (double(wc) / double(den));
          }
          Index id;
          if (nz == 1) {
            id = std::get<0>(w[0]);  // an input corner
          } else if (nz == 8) {
            id = r.mesh.add_node(p);  // strictly inside: seen by this hex only
          } else {
            Key key;
            key.fill({kNone, 0, 1});
            std::sort(w.begin(), w.end());
            std::copy(w.begin(), w.begin() + nz, key.begin());
            auto [it, fresh] = shared.try_emplace(key, kNone);
            if (fresh) it->second = r.mesh.add_node(p);
            id = it->second;
          }
          at(i, j, l) = id;
        }
    for (int l = 0; l < n2; ++l)
      for (int j = 0; j < n1; ++j)
        for (int i = 0; i < n0; ++i) {
          Hex s;
          for (int c = 0; c < 8; ++c)
            s[c] = at(i + ref::kCorner[c][0], j + ref::kCorner[c][1], l + ref::kCorner[c][2]);
          r.mesh.add_hex(s);
          r.parent.push_back(h);
          if (!labels.empty()) {
            // Local face 2a (2a+1) of the sub-hex lies on the parent's face 2a (2a+1) when
            // the sub-hex is first (last) along axis a; otherwise it is a new inner face.
            const int q[3] = {i, j, l};
            std::array<int, 6> lab;
            for (int a = 0; a < 3; ++a) {
              lab[2 * a] = q[a] == 0 ? labels[h][2 * a] : kNoLabel;
              lab[2 * a + 1] = q[a] == d[h][a] - 1 ? labels[h][2 * a + 1] : kNoLabel;
            }
            r.labels.push_back(lab);
          }
        }
  }
  return r;
}

Divisions divisions_from_sheets(const Sheets& sheets, const std::vector<int>& sheet_count) {
  if (sheet_count.size() != static_cast<size_t>(sheets.count()))
    throw Error("refine: " + std::to_string(sheet_count.size()) + " sheet counts for " +
                std::to_string(sheets.count()) + " sheets");
  Divisions d(sheets.hex_sheet.size());
  for (size_t h = 0; h < d.size(); ++h)
    for (int g = 0; g < 3; ++g) d[h][g] = sheet_count[sheets.hex_sheet[h][g]];
  return d;
}

namespace {

/// An interior block edge a-b that runs along a model surface at a small offset (a layer of
/// blocks against a curved wall, a ring around a hole) follows it: its point at t is the
/// surface's point nearest the chord's, moved by the offsets of a and b blended linearly. On a
/// plane this is the chord itself; across the layer (a on the surface, b off it along the
/// normal) it is the chord too; along a curved wall it is the parallel curve, so the layer's
/// far side bends with the wall instead of being cut by its bulge. The surface: one that both
/// ends are within half the edge's length of, where the chord's middle lies less than half
/// the ends' nearer distance from it, on their side, or beyond it: where the layer would
/// be pinched or cut (of several, the most pinched).
/// Where another model surface faces the wall across a gap (a hole near a side), the offset
/// is at most the ends' share of that gap, blended likewise, and at most half of it: the
/// layers on both sides of the edge keep their part where the gap narrows (a hole 0.25 from a
/// side: refined min scaled Jacobian 0.07 along the chord, 0.90 so; docs/generator.md).
struct AlongSurface {
  int surface = -1;
  Vec3 offset_a, offset_b;
  std::vector<int> across;       // the surfaces that may face the wall across a gap
  double share_a = 1, share_b = 1;  // the ends' offsets over their gaps (1: no gap)
};

/// The gap from the wall point w along the unit normal n to the nearest surface of `across`
/// (infinite when none faces it): the surface's point nearest w + n o, when it lies within
/// 45 degrees of n from w, measured along n.
double gap_across(const std::vector<int>& across, const Vec3& w, const Vec3& n, double o, const Projector& targets) {
  double g = std::numeric_limits<double>::infinity();
  for (int s : across) {
    const Vec3 v = targets.project_to_surface(s, w + n * o) - w;
    const double along_n = dot(v, n);
    if (along_n > 0.7071 * norm(v)) g = std::min(g, along_n);
  }
  return g;
}

AlongSurface surface_along(const Vec3& a, const Vec3& b, const std::vector<int>& surfaces, const Projector& targets,
                           const std::vector<int>& own) {
  constexpr double kPinch = 0.5;
  AlongSurface best;
  const Vec3 m = (a + b) * 0.5;
  double best_r = std::numeric_limits<double>::infinity();
  auto along_own = [&](const Vec3& p, const Vec3& o) {  // o within 30 degrees of own's tangents
    for (int s : own) {
      Vec3 n{0, 0, 0};
      targets.project_to_surface(s, p, &n);
      if (std::abs(dot(o, n)) > 0.5 * norm(o) * norm(n)) return false;
    }
    return true;
  };
  for (int s : surfaces) {
    const Vec3 oa = a - targets.project_to_surface(s, a), ob = b - targets.project_to_surface(s, b);
    if (!(std::max(norm(oa), norm(ob)) < 0.5 * norm(b - a))) continue;
    // Bent only where the chord would come too close to the wall: of such walls, the one the
    // chord's middle comes closest to, over the ends' nearer distance (in a gap between two
    // surfaces, the curved wall whose bulge the chord cuts, not the plane across the gap).
    // An edge on a surface of its own bends along the wall only where its offsets lie along
    // that surface (a layer's far edge on an end face), not where the surface faces the wall
    // (a side across a gap: bent, it would leave the side and be pressed back onto it).
    if (!own.empty() && !(along_own(a, oa) && along_own(b, ob))) continue;
    const Vec3 om = m - targets.project_to_surface(s, m);
    const double side = dot(om, oa + ob) >= 0 ? 1.0 : -1.0;
    const double near = std::min(norm(oa), norm(ob));
    if (side * norm(om) >= kPinch * near) continue;
    const double r = side * norm(om) / std::max(near, 1e-300);
    if (r < best_r) best_r = r, best.surface = s, best.offset_a = oa, best.offset_b = ob;
  }
  if (best.surface < 0) return best;
  for (int s : surfaces)
    if (s != best.surface && !std::count(own.begin(), own.end(), s)) best.across.push_back(s);
  auto share = [&](const Vec3& p, const Vec3& o) {
    const double d = norm(o);
    if (!(d > 0)) return 1.0;
    return std::min(1.0, d / gap_across(best.across, p - o, o / d, d, targets));
  };
  best.share_a = share(a, best.offset_a), best.share_b = share(b, best.offset_b);
  return best;
}

Vec3 along(const AlongSurface& w, const Vec3& a, const Vec3& b, double t, const Projector& targets) {
  const Vec3 p = a + (b - a) * t;
  const Vec3 on = targets.project_to_surface(w.surface, p);
  const Vec3 off = w.offset_a * (1 - t) + w.offset_b * t;
  // At most half the gap, except near an end that lies beyond the middle of its own gap (the
  // cap falls from the end's share to 1/2 as (1 - t)^4, so the edge still ends at its end).
  const double cap = 0.5 + std::max(0.0, w.share_a - 0.5) * std::pow(1 - t, 4) + std::max(0.0, w.share_b - 0.5) * std::pow(t, 4);
  const double o = norm(off), share = std::min(cap, w.share_a * (1 - t) + w.share_b * t);
  if (!(o > 0) || w.across.empty()) return on + off;
  const double g = gap_across(w.across, on, off / o, o, targets);
  return on + off * std::min(1.0, share * g / o);
}

/// A polyline's cumulative measures at its points, each from 0 to 1: by arc length, and by
/// arc length plus as much again for its turning where it bends (a fillet between flats gets
/// its share of the nodes). `graded`: that share grows with the turning instead, as much again
/// only at 90 degrees (a projection that is nearly straight but kinks is spread by its length).
struct PathMeasure {
  std::vector<double> length, with_turning;
  double turning = 0;  // radians
};

PathMeasure path_measure(const std::vector<Vec3>& s, bool graded) {
  const int M = static_cast<int>(s.size()) - 1;
  std::vector<double> seg(M + 1, 0), turn(M + 1, 0);
  double total_len = 0;
  PathMeasure pm;
  for (int k = 1; k <= M; ++k) {
    seg[k] = norm(s[k] - s[k - 1]);
    total_len += seg[k];
    if (k < M) {
      const Vec3 u = s[k] - s[k - 1], w = s[k + 1] - s[k];
      const double nu = norm(u), nw = norm(w);
      if (nu > 0 && nw > 0) turn[k] = std::acos(std::clamp(dot(u, w) / (nu * nw), -1.0, 1.0));
      pm.turning += turn[k];
    }
  }
  if (!(total_len > 0)) return {};
  const double share = !(pm.turning > 1e-3) ? 0.0 : graded ? std::min(1.0, pm.turning / (std::numbers::pi / 2)) : 1.0;
  pm.length.assign(M + 1, 0);
  pm.with_turning.assign(M + 1, 0);
  for (int k = 1; k <= M; ++k) {
    pm.length[k] = pm.length[k - 1] + seg[k] / total_len;
    pm.with_turning[k] = pm.with_turning[k - 1] + seg[k] / total_len +
                         (share > 0 ? share * 0.5 * (turn[k - 1] + (k < M ? turn[k] : 0)) / pm.turning : 0);
  }
  for (double& x : pm.with_turning) x /= pm.with_turning[M];
  return pm;
}

/// Where the cumulative measure cum (ascending, 0 to 1) reaches x: the segment k (points k - 1
/// and k) and the fraction along it.
std::pair<int, double> locate(const std::vector<double>& cum, double x) {
  const int M = static_cast<int>(cum.size()) - 1;
  const int k = std::clamp(static_cast<int>(std::upper_bound(cum.begin(), cum.end(), x) - cum.begin()), 1, M);
  const double span = cum[k] - cum[k - 1];
  return {k, span > 0 ? std::clamp((x - cum[k - 1]) / span, 0.0, 1.0) : 0.0};
}

/// Blends the fractions at (0 to 1, ascending) toward equal steps just enough that no step
/// is below a quarter of an equal one: where a path turns sharply at one point (a projection
/// that jumps near a corner), its turning's share would stack nodes onto each other.
void keep_apart(std::vector<double>& at) {
  const int n = static_cast<int>(at.size()) - 1;
  const double equal = 1.0 / n, least = 0.25 * equal;
  double blend = 0;
  for (int t = 1; t <= n; ++t) {
    const double step = at[t] - at[t - 1];
    if (step < least) blend = std::max(blend, (least - step) / (equal - step));
  }
  for (int t = 0; t <= n; ++t) at[t] = (1 - blend) * at[t] + blend * t * equal;
}

/// Block edges on the model turning less than this keep no measure of their own
/// (match_opposite_edges).
constexpr double kFixedTurning = 10 * std::numbers::pi / 180;

/// A block edge as it is placed: its nodes from its lower corner to its higher one, the path
/// they are spread along (its chord, bent along a wall it runs beside, or that projected onto
/// its curve or surface), and each node's fraction along the path: of its arc length on the
/// model, of its chord's parameter in the volume (a bent edge keeps the chord's steps).
struct BlockEdge {
  std::vector<Index> nodes;
  std::vector<Vec3> path;
  std::vector<double> measure;  // the path's cumulative fraction at its points, 0 to 1
  std::vector<double> at;       // one per node, 0 to 1; empty: a degenerate edge, left as it is
  bool on_model = false;        // on a curve or across a surface: its nodes are projected
  bool fixed = false;           // on the model and turning: its own measure stands
};

/// The closest point of node v's entity (node_entities.hpp) to p: p itself in the volume, at a
/// vertex, or where the targets lack the entity.
struct OntoEntity {
  const std::vector<std::vector<int>>& ent;
  const Projector& targets;
  Vec3 operator()(Index v, const Vec3& p) const {
    const auto& s = ent[v];
    if (s.size() == 1 && targets.has_surface(s[0])) return targets.project_to_surface(s[0], p);
    if (s.size() == 2 && targets.has_curve(s[0], s[1])) return targets.project_to_curve(s[0], s[1], p);
    return p;
  }
};

/// The block edge through `nodes` (corner to corner) with its path and its nodes' natural
/// fractions: on the model at equal measure (path_measure; `graded`, and then kept apart), in
/// the volume at equal steps of its chord. `surfaces`: the model's surfaces on the boundary; an
/// edge in the volume or across one surface that `may_bend` follows a wall it runs beside
/// (surface_along), and is then added to `bent`.
BlockEdge block_edge(std::vector<Index> nodes, const HexMesh& m, const OntoEntity& onto, const std::vector<int>& surfaces,
                     bool may_bend, bool graded, std::vector<std::array<Index, 2>>& bent) {
  BlockEdge be;
  be.nodes = std::move(nodes);
  const int n = static_cast<int>(be.nodes.size()) - 1;
  const Index mid = be.nodes[n / 2];
  const std::vector<int>& own = onto.ent[mid];
  const Vec3 a = m.nodes[be.nodes.front()], b = m.nodes[be.nodes.back()];
  be.on_model = !own.empty();
  // In the volume an edge is straight, or runs along the surface it runs beside. An edge
  // across one surface (not on a curve) beside another surface follows that one too, then its
  // own, where its chord would pass beyond that wall: a layer's far edge on a flat end face
  // bends with the curved wall it lines. (Where the chord only comes close, the smoothing of
  // the nodes on a plane does better: a hole 0.47 from a side, min SJ 0.84 against 0.21 when
  // bent from a quarter of the offset.)
  AlongSurface w;
  if (may_bend && own.size() <= 1) {
    std::vector<int> others;
    for (int l : surfaces)
      if (own.empty() || l != own[0]) others.push_back(l);
    w = surface_along(a, b, others, onto.targets, own);
    if (w.surface >= 0) bent.push_back({be.nodes.front(), be.nodes.back()});
  }
  const int M = 16 * n;
  be.path.resize(M + 1);
  for (int k = 0; k <= M; ++k) {
    const double t = double(k) / M;
    const Vec3 p = w.surface >= 0 ? along(w, a, b, t, onto.targets) : a + (b - a) * t;
    be.path[k] = k == 0 ? a : k == M ? b : be.on_model ? onto(mid, p) : p;
  }
  const PathMeasure pm = path_measure(be.path, graded);
  if (pm.length.empty()) return be;  // a degenerate block edge
  be.fixed = be.on_model && pm.turning >= kFixedTurning;
  if (!be.on_model) {
    for (int k = 0; k <= M; ++k) be.measure.push_back(double(k) / M);
    for (int t = 0; t <= n; ++t) be.at.push_back(double(t) / n);
    return be;
  }
  be.measure = pm.length;
  for (int t = 0; t <= n; ++t) {
    const auto [k, f] = locate(pm.with_turning, double(t) / n);
    be.at.push_back(pm.length[k - 1] + (pm.length[k] - pm.length[k - 1]) * f);
  }
  if (graded) keep_apart(be.at);
  return be;
}

/// Opposite edges of a block face spread their nodes alike. An edge on a curve or surface
/// that turns keeps its own measure (kFixedTurning); every other edge takes the mean of its
/// opposite edges' fractions, over every block face it bounds (Gauss-Seidel sweeps). A Coons
/// patch between a fillet's edge, its nodes gathered on the fillet, and a straight edge spread
/// by length slants its rows and flattens its hexes: a rounded pocket's ring of blocks, 11
/// inverted hexes as placed; matched, none.
void match_opposite_edges(std::vector<BlockEdge>& E, const HexMesh& blocks, const std::vector<std::array<int, 12>>& of_block) {
  struct Opposite {
    int edge;
    bool reversed;
  };
  std::vector<std::vector<Opposite>> opp(E.size());
  for (Index h = 0; h < blocks.num_hexes(); ++h)
    for (int f = 0; f < 6; ++f) {
      const auto& c = ref::kFaces[f];
      const auto side = ref::face_edges(f);
      for (int k = 0; k < 4; ++k) {
        // Side k runs c[k] -> c[k+1]; its opposite, parallel to it, c[k+3] -> c[k+2].
        const int e = of_block[h][side[k]], o = of_block[h][side[(k + 2) % 4]];
        if (e < 0 || o < 0 || E[o].at.empty()) continue;
        const bool e_forward = blocks.hexes[h][c[k]] == E[e].nodes.front();
        const bool o_forward = blocks.hexes[h][c[(k + 3) % 4]] == E[o].nodes.front();
        opp[e].push_back({o, e_forward != o_forward});
      }
    }
  for (int sweep = 0; sweep < 64; ++sweep) {
    double change = 0;
    for (size_t e = 0; e < E.size(); ++e) {
      if (E[e].fixed || E[e].at.empty() || opp[e].empty()) continue;
      const int n = static_cast<int>(E[e].at.size()) - 1;
      for (int t = 1; t < n; ++t) {
        double sum = 0;
        for (const Opposite& o : opp[e]) sum += o.reversed ? 1 - E[o.edge].at[n - t] : E[o.edge].at[t];
        const double x = sum / static_cast<double>(opp[e].size());
        change = std::max(change, std::abs(x - E[e].at[t]));
        E[e].at[t] = x;
      }
    }
    if (change < 1e-6) break;
  }
}

/// The block edges of every block of `lat` (each once), and of_block[h][e]: block h's local
/// edge e among them (-1 where it has no inner node).
std::vector<BlockEdge> block_edges(const HexMesh& m, const std::vector<Lattice>& lat, const OntoEntity& onto,
                                   const std::vector<int>& surfaces, const std::set<std::array<Index, 2>>& straight,
                                   const std::set<std::array<Index, 2>>& graded, std::vector<std::array<int, 12>>& of_block,
                                   std::vector<std::array<Index, 2>>& bent) {
  std::vector<BlockEdge> E;
  of_block.assign(lat.size(), {});
  std::map<std::array<Index, 3>, int> edge_id;  // corners ascending, and the node next to the first
  for (size_t h = 0; h < lat.size(); ++h) {
    const Lattice& L = lat[h];
    for (int e = 0; e < 12; ++e) {
      of_block[h][e] = -1;
      const int g = ref::edge_group(e);
      const int n = L.n[g];
      if (n < 2) continue;
      const auto& c0 = ref::kCorner[ref::kEdges[e][0]];
      auto node = [&](int t) {
        int q[3] = {c0[0] * L.n[0], c0[1] * L.n[1], c0[2] * L.n[2]};
        q[g] = t;
        return L.node(q[0], q[1], q[2]);
      };
      const bool forward = node(0) < node(n);
      const std::array<Index, 3> key{std::min(node(0), node(n)), std::max(node(0), node(n)), forward ? node(1) : node(n - 1)};
      auto [it, fresh] = edge_id.try_emplace(key, static_cast<int>(E.size()));
      of_block[h][e] = it->second;
      if (!fresh) continue;  // shared with a block done before
      std::vector<Index> nodes;
      for (int t = 0; t <= n; ++t) nodes.push_back(node(forward ? t : n - t));
      const std::array<Index, 2> corners{nodes.front(), nodes.back()};
      E.push_back(block_edge(std::move(nodes), m, onto, surfaces, !straight.count(corners), graded.count(corners) > 0, bent));
    }
  }
  return E;
}

/// Block faces: Coons patches of their four edges (placed), projected onto the face's surface.
void place_block_faces(HexMesh& m, const std::vector<Lattice>& lat, const OntoEntity& onto, std::vector<char>& placed) {
  for (size_t h = 0; h < lat.size(); ++h) {
    const Lattice& L = lat[h];
    for (int f = 0; f < 6; ++f) {
      const int a = ref::face_axis(f), u = (a + 1) % 3, w = (a + 2) % 3;
      const int nu = L.n[u], nw = L.n[w];
      if (nu < 2 || nw < 2) continue;
      const int fixed = (f % 2) ? L.n[a] : 0;
      auto node = [&](int i, int k) {
        int q[3];
        q[a] = fixed, q[u] = i, q[w] = k;
        return L.node(q[0], q[1], q[2]);
      };
      if (placed[node(1, 1)]) continue;
      auto P = [&](int i, int k) { return m.nodes[node(i, k)]; };
      for (int k = 1; k < nw; ++k)
        for (int i = 1; i < nu; ++i) {
          const double s = double(i) / nu, t = double(k) / nw;
          const Vec3 p = P(i, 0) * (1 - t) + P(i, nw) * t + P(0, k) * (1 - s) + P(nu, k) * s -
                         (P(0, 0) * ((1 - s) * (1 - t)) + P(nu, 0) * (s * (1 - t)) + P(0, nw) * ((1 - s) * t) +
                          P(nu, nw) * (s * t));
          const Index v = node(i, k);
          m.nodes[v] = onto(v, p);
          placed[v] = 1;
        }
    }
  }

}

/// Block interiors: transfinite interpolation of the six faces (placed).
void place_block_interiors(HexMesh& m, const std::vector<Lattice>& lat) {
  for (size_t h = 0; h < lat.size(); ++h) {
    const Lattice& L = lat[h];
    const auto [n0, n1, n2] = L.n;
    auto X = [&](int i, int j, int l) { return m.nodes[L.node(i, j, l)]; };
    for (int l = 1; l < n2; ++l)
      for (int j = 1; j < n1; ++j)
        for (int i = 1; i < n0; ++i) {
          const double u = double(i) / n0, v = double(j) / n1, w = double(l) / n2;
          const double U[2] = {1 - u, u}, V[2] = {1 - v, v}, W[2] = {1 - w, w};
          const int I[2] = {0, n0}, J[2] = {0, n1}, K[2] = {0, n2};
          Vec3 p{0, 0, 0};
          for (int x = 0; x < 2; ++x) p += X(I[x], j, l) * U[x] + X(i, J[x], l) * V[x] + X(i, j, K[x]) * W[x];
          for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
              p -= X(I[x], J[y], l) * (U[x] * V[y]) + X(i, J[x], K[y]) * (V[x] * W[y]) +
                   X(I[x], j, K[y]) * (U[x] * W[y]);
          for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
              for (int z = 0; z < 2; ++z) p += X(I[x], J[y], K[z]) * (U[x] * V[y] * W[z]);
          m.nodes[L.node(i, j, l)] = p;
        }
  }
}

}  // namespace

std::vector<std::array<Index, 2>> place_on_model(Refined& r, const HexMesh& blocks, const Divisions& d,
                                                 const Projector& targets,
                                                 const std::set<std::array<Index, 2>>& straight,
                                                 const std::set<std::array<Index, 2>>& graded) {
  std::vector<std::array<Index, 2>> bent;
  if (r.labels.empty()) return bent;  // no surfaces: the trilinear placement stands
  HexMesh& m = r.mesh;
  const Topology topo = build_topology(m);
  const std::vector<std::vector<int>> ent = node_surface_labels(m, topo, r.labels);
  const OntoEntity onto{ent, targets};
  std::vector<char> placed(m.nodes.size(), 0);
  for (Index v = 0; v < blocks.num_nodes(); ++v) placed[v] = 1;  // block corners stay

  std::vector<int> surfaces;  // the model surfaces on the boundary (the targets have no cut)
  for (const auto& hl : r.labels)
    for (int l : hl)
      if (l >= 0 && targets.has_surface(l)) surfaces.push_back(l);
  std::sort(surfaces.begin(), surfaces.end());
  surfaces.erase(std::unique(surfaces.begin(), surfaces.end()), surfaces.end());

  std::vector<Lattice> lat(blocks.hexes.size());
  for (Index h = 0, first = 0; h < blocks.num_hexes(); ++h) {
    lat[h] = {d[h], first, &m};
    first += static_cast<Index>(d[h][0]) * d[h][1] * d[h][2];
  }

  // 1. Block edges: their paths (the chord, bent along a wall it runs beside, projected onto
  // its curve or surface) and their nodes' measures along them; then opposite edges matched.
  std::vector<std::array<int, 12>> of_block;
  std::vector<BlockEdge> E = block_edges(m, lat, onto, surfaces, straight, graded, of_block, bent);
  match_opposite_edges(E, blocks, of_block);
  for (BlockEdge& be : E) {
    const int n = static_cast<int>(be.nodes.size()) - 1;
    for (int t = 1; t < n; ++t) {
      const Index v = be.nodes[t];
      placed[v] = 1;
      if (be.at.empty()) continue;  // a degenerate block edge: left as it is
      const auto [k, f] = locate(be.measure, be.at[t]);
      const Vec3 p = be.path[k - 1] + (be.path[k] - be.path[k - 1]) * f;
      m.nodes[v] = be.on_model ? onto(v, p) : p;
    }
  }

  place_block_faces(m, lat, onto, placed);
  place_block_interiors(m, lat);
  std::sort(bent.begin(), bent.end());
  return bent;
}

}  // namespace funsheet
