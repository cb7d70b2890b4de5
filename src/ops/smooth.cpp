#include "ops/smooth.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "ops/node_entities.hpp"

namespace funsheet {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A frame of Verdict's scaled Jacobian as three column vectors: the corner frames
// (ref::kJacobianFrame) and, for f = 8, the principal axes over 4 (edge-sized).
struct Frame {
  Vec3 s[3];
};
double det(const Frame& F) { return dot(F.s[0], cross(F.s[1], F.s[2])); }

// w[i][f]: the frame's columns are S = sum_i p_i (x) w[i][f], so moving node i by dx changes
// column j by w[i][f][j] dx. Zero when frame f does not depend on node i.
struct Weights {
  std::array<std::array<Vec3, 9>, 8> w{};
  std::array<std::array<bool, 9>, 8> uses{};
  Weights() {
    for (int c = 0; c < 8; ++c) {
      w[c][c] = {-1, -1, -1};
      uses[c][c] = true;
      for (int j = 0; j < 3; ++j) {
        int n = ref::kJacobianFrame[c][j];
        Vec3 e{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0};
        w[n][c] = e;
        uses[n][c] = true;
      }
    }
    for (int i = 0; i < 8; ++i) {
      const auto& q = ref::kCorner[i];
      w[i][8] = Vec3{2.0 * q[0] - 1, 2.0 * q[1] - 1, 2.0 * q[2] - 1} * 0.25;
      uses[i][8] = true;
    }
  }
};
const Weights& weights() {
  static const Weights W;
  return W;
}

Frame frame(const HexMesh& m, const Hex& x, int f) {
  Frame F;
  if (f < 8) {
    const Vec3& p = m.nodes[x[f]];
    for (int j = 0; j < 3; ++j) F.s[j] = m.nodes[x[ref::kJacobianFrame[f][j]]] - p;
  } else {  // the principal axes over 4 (weights[i][8])
    const Vec3 &p0 = m.nodes[x[0]], &p1 = m.nodes[x[1]], &p2 = m.nodes[x[2]], &p3 = m.nodes[x[3]],
               &p4 = m.nodes[x[4]], &p5 = m.nodes[x[5]], &p6 = m.nodes[x[6]], &p7 = m.nodes[x[7]];
    Vec3 a = p6 - p0, b = p5 - p3, c = p2 - p4, d = p1 - p7;  // the 4 main diagonals
    F.s[0] = (a + b + c + d) * 0.25;  // + for x = 1: nodes 1, 2, 5, 6
    F.s[1] = (a - b + c - d) * 0.25;  // + for y = 1: nodes 2, 3, 6, 7
    F.s[2] = (a + b - c - d) * 0.25;  // + for z = 1: nodes 4, 5, 6, 7
  }
  return F;
}

// d det / d x for a node with weight vector w: sum_j w_j (s_{j+1} x s_{j+2}).
Vec3 det_gradient(const Frame& F, const Vec3& w) {
  return cross(F.s[1], F.s[2]) * w[0] + cross(F.s[2], F.s[0]) * w[1] +
         cross(F.s[0], F.s[1]) * w[2];
}

struct Incidence {
  Index hex;
  int local;
};

class Smoother {
 public:
  Smoother(HexMesh& m, const FaceLabels& labels, const Projector& proj,
           const std::function<bool(const std::vector<int>&)>& keep, double face_fit)
      : m_(m), proj_(proj), face_fit_(face_fit) {
    Topology topo = build_topology(m);
    if (face_fit_ > 0) {
      faces_at_.resize(m.nodes.size());
      for (Index f : topo.boundary_faces) {
        const HexFace& q = topo.face_hexes[f][0];
        const int s = labels[q.hex][q.local];
        if (!proj.has_surface(s)) continue;
        for (Index v : topo.faces[f]) faces_at_[v].push_back({q.hex, q.local, s, 0});
      }
    }
    surfaces_ = node_surface_labels(m, topo, labels);
    kind_.assign(m.nodes.size(), 3);
    inc_.resize(m.nodes.size());
    for (Index v = 0; v < m.num_nodes(); ++v) {
      for (Index h : topo.node_hexes[v])
        for (int i = 0; i < 8; ++i)
          if (m.hexes[h][i] == v) inc_[v].push_back({h, i});
      const auto& s = surfaces_[v];
      int dim = entity_dimension(s);
      if (dim == 2 && !proj.has_surface(s[0]))
        throw Error("smooth: surface " + std::to_string(s[0]) +
                    " has no projection target (is the model the mesh's model?)");
      if (dim == 1 && !proj.has_curve(s[0], s[1])) dim = 0;  // no such curve: keep it
      if (inc_[v].empty() || (keep && (dim == 1 || dim == 2) && keep(s))) dim = 0;
      kind_[v] = dim;
    }
    // Edge neighbours within the entity, for the Laplacian.
    nbrs_.resize(m.nodes.size());
    for (Index e = 0; e < topo.num_edges(); ++e) {
      auto [a, b] = topo.edges[e];
      for (auto [u, w] : {std::pair{a, b}, std::pair{b, a}}) {
        if (kind_[u] == 3 || (topo.is_boundary_edge[e] &&
                              std::includes(surfaces_[w].begin(), surfaces_[w].end(),
                                            surfaces_[u].begin(), surfaces_[u].end())))
          nbrs_[u].push_back(w);
      }
    }
  }

  std::array<Index, 4> by_dimension() const {
    std::array<Index, 4> c{};
    for (size_t v = 0; v < surfaces_.size(); ++v) c[entity_dimension(surfaces_[v])]++;
    return c;
  }
  Index fixed() const { return static_cast<Index>(std::count(kind_.begin(), kind_.end(), 0)); }

  struct FaceAt {  // a boundary face at a node (with face_fit)
    Index hex;
    int local, surface;
    double diag0 = 0;  // the face's longer diagonal when the descent began
  };
  std::array<Vec3, 4> corners(const FaceAt& fa) const {
    const auto& fc = ref::kFaces[fa.local];
    const Hex& x = m_.hexes[fa.hex];
    return {m_.nodes[x[fc[0]]], m_.nodes[x[fc[1]]], m_.nodes[x[fc[2]]], m_.nodes[x[fc[3]]]};
  }
  static double longer_diagonal(const std::array<Vec3, 4>& q) { return std::max(norm(q[2] - q[0]), norm(q[3] - q[1])); }

  // The largest distance of a boundary face's centroid at v from its surface, over the
  // face's longer diagonal (0 without face_fit); with `fixed`, over the diagonal it had when
  // the descent began, so that a move cannot lower it by stretching the face.
  double face_misfit(Index v, bool fixed = false) const {
    double worst = 0;
    if (faces_at_.empty()) return worst;
    for (const FaceAt& fa : faces_at_[v]) {
      const std::array<Vec3, 4> q = corners(fa);
      const double diag = fixed ? fa.diag0 : longer_diagonal(q);
      if (!(diag > 0)) continue;
      const Vec3 g = (q[0] + q[1] + q[2] + q[3]) / 4.0;
      worst = std::max(worst, norm(g - proj_.project_to_surface(fa.surface, g)) / diag);
    }
    return worst;
  }
  // One sweep of descent on the misfit of the boundary nodes whose faces are off their
  // surfaces by more than face_fit: steps along the node's entity of a fifth of its local
  // edge length, halved down to 1/80, kept where the misfit drops and no frame at the node
  // inverts. Returns how many nodes moved. The misfit is taken over each face's diagonal as
  // the descent found it: over its current one, a move could lower it by stretching the face
  // along the wall (a shallow blind hole's 90-degree faces, off by 0.21: its refined mesh
  // fell from min SJ 0.86 to 0.28), not by spreading the corners along the bend.
  Index fit_sweep() {
    if (!diag0_set_) {
      for (auto& at : faces_at_)
        for (FaceAt& fa : at) fa.diag0 = longer_diagonal(corners(fa));
      diag0_set_ = true;
    }
    Index moved = 0;
    for (Index v = 0; v < m_.num_nodes(); ++v) {
      if (kind_[v] != 1 && kind_[v] != 2) continue;
      double misfit = face_misfit(v, true);
      if (!(misfit > face_fit_)) continue;
      const Local L = local(v);
      Vec3 B[3];
      const int k = basis(v, B);
      bool any = false;
      for (double h = 0.2 * L.length; h > L.length / 80 && misfit > face_fit_; h *= 0.5)
        for (int a = 0; a < k; ++a)
          for (double sign : {1.0, -1.0}) {
            const Vec3 x0 = m_.nodes[v];
            m_.nodes[v] = constrain(v, x0 + B[a] * (sign * h));
            const double now = face_misfit(v, true);
            if (now < misfit - 1e-9 && local(v).min_det > 0 && allowed(v, x0)) {
              misfit = now, any = true;
            } else {
              m_.nodes[v] = x0;
            }
          }
      moved += any;
    }
    return moved;
  }

  // Whether a move that left v's faces at misfit `now` (before: `before`) is allowed.
  bool fits(double now, double before) const { return now <= std::max(before, face_fit_) + 1e-12; }
  // Whether SmoothOptions::allow keeps v's move from x0 (to where it is now).
  bool allowed(Index v, const Vec3& x0) const { return !allow || allow(v, x0); }
  std::function<bool(Index, const Vec3&)> allow;

  Vec3 constrain(Index v, const Vec3& x, Vec3* dir = nullptr) const {
    const auto& s = surfaces_[v];
    if (kind_[v] == 2) return proj_.project_to_surface(s[0], x, dir);
    if (kind_[v] == 1) return proj_.project_to_curve(s[0], s[1], x, dir);
    return x;
  }

  // A node already on its surface/curve up to rounding stays where it is (bit for bit):
  // re-projecting it would only add rounding noise, which can lower the minimum scaled
  // Jacobian by an ulp and break "the minimum never decreases" on valid meshes.
  void project_boundary() {
    for (Index v = 0; v < m_.num_nodes(); ++v)
      if (kind_[v] == 1 || kind_[v] == 2) {
        const Vec3 q = constrain(v, m_.nodes[v]);
        if (norm(q - m_.nodes[v]) > 1e-13 * (1 + norm(m_.nodes[v]))) m_.nodes[v] = q;
      }
  }

  // Local quantities of node v: over its incident hexes, the minimum and the sum of their
  // scaled Jacobians (Verdict's: min over each hex's 9 frames); over the frames that depend
  // on v, the minimum determinant and the mean edge length.
  struct Local {
    double min_det = kInf, min_sj = kInf, sum_sj = 0, length = 0;
    /// Lexicographic order of the goal: a higher minimum first, then a higher sum (mean).
    bool at_least(const Local& o) const {
      return min_sj > o.min_sj + 1e-12 || (min_sj >= o.min_sj && sum_sj >= o.sum_sj - 1e-12);
    }
  };
  Local local(Index v) const {
    Local L;
    int n = 0;
    const auto& W = weights();
    for (auto [h, i] : inc_[v]) {
      double hex_sj = kInf;
      for (int f = 0; f < 9; ++f) {
        Frame F = frame(m_, m_.hexes[h], f);
        double d = det(F), l0 = norm(F.s[0]), l1 = norm(F.s[1]), l2 = norm(F.s[2]);
        double l = l0 * l1 * l2;
        hex_sj = std::min(hex_sj, l > 0 ? d / l : 0.0);
        if (!W.uses[i][f]) continue;
        L.min_det = std::min(L.min_det, d);
        L.length += l0 + l1 + l2;
        n += 3;
      }
      L.min_sj = std::min(L.min_sj, hex_sj);
      L.sum_sj += hex_sj;
    }
    if (n) L.length /= n;
    return L;
  }

  // Regularised mean-ratio energy of v's frames and its gradient (see smooth.hpp).
  double energy(Index v, double delta, Vec3* grad) const {
    const auto& W = weights();
    double E = 0;
    Vec3 g{0, 0, 0};
    for (auto [h, i] : inc_[v])
      for (int f = 0; f < 9; ++f) {
        if (!W.uses[i][f]) continue;
        Frame F = frame(m_, m_.hexes[h], f);
        double s = det(F);
        double r = std::sqrt(s * s + 4 * delta * delta);
        double hs = 0.5 * (s + r);
        if (!(hs > 0)) return kInf;
        double f2 = dot(F.s[0], F.s[0]) + dot(F.s[1], F.s[1]) + dot(F.s[2], F.s[2]);
        double eta = f2 / (3 * std::cbrt(hs * hs));
        E += eta;
        if (grad) {
          const Vec3& w = W.w[i][f];
          Vec3 Sw = F.s[0] * w[0] + F.s[1] * w[1] + F.s[2] * w[2];
          g += (Sw * (2 / f2) - det_gradient(F, w) * (2.0 / (3.0 * r))) * eta;
        }
      }
    if (grad) *grad = g;
    return E;
  }

  // Soft minimum of the scaled Jacobians of v's frames and its gradient.
  double soft_min_sj(Index v, double beta, Vec3* grad) const {
    const auto& W = weights();
    sj_.clear();
    sjg_.clear();
    for (auto [h, i] : inc_[v])
      for (int f = 0; f < 9; ++f) {
        if (!W.uses[i][f]) continue;
        Frame F = frame(m_, m_.hexes[h], f);
        double q[3] = {dot(F.s[0], F.s[0]), dot(F.s[1], F.s[1]), dot(F.s[2], F.s[2])};
        double l = std::sqrt(q[0] * q[1] * q[2]);
        if (!(l > 0)) {
          sj_.push_back(0);
          sjg_.push_back({0, 0, 0});
          continue;
        }
        const Vec3& w = W.w[i][f];
        double s = det(F) / l;
        Vec3 g = det_gradient(F, w) / l -
                 (F.s[0] * (w[0] / q[0]) + F.s[1] * (w[1] / q[1]) + F.s[2] * (w[2] / q[2])) * s;
        sj_.push_back(s);
        sjg_.push_back(g);
      }
    double mn = *std::min_element(sj_.begin(), sj_.end());
    double z = 0;
    Vec3 g{0, 0, 0};
    for (size_t k = 0; k < sj_.size(); ++k) {
      double e = std::exp(-beta * (sj_[k] - mn));
      z += e;
      g += sjg_[k] * e;
    }
    *grad = g / z;
    return mn - std::log(z) / beta;
  }

  // Orthonormal basis of the directions node v may move in at its position.
  int basis(Index v, Vec3 B[3]) const {
    Vec3 d;
    if (kind_[v] == 3) {
      B[0] = {1, 0, 0}, B[1] = {0, 1, 0}, B[2] = {0, 0, 1};
      return 3;
    }
    constrain(v, m_.nodes[v], &d);
    if (kind_[v] == 1) {
      B[0] = d;
      return 1;
    }
    Vec3 u = std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    B[0] = normalized(u - d * dot(u, d));
    B[1] = cross(d, B[0]);
    return 2;
  }

  // One damped Newton step on energy(v, delta) within v's entity. With `monotone`, a move
  // must also keep the minimum scaled Jacobian of v's frames from decreasing.
  bool newton_step(Index v, double delta, double length, bool monotone) {
    const Vec3 x0 = m_.nodes[v];
    Vec3 g;
    double E0 = energy(v, delta, &g);
    if (!std::isfinite(E0)) return false;
    const Local before = monotone ? local(v) : Local{};
    const double misfit = face_misfit(v);
    Vec3 B[3];
    int k = basis(v, B);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d gr = Eigen::Vector3d::Zero();
    for (int a = 0; a < k; ++a) gr[a] = dot(B[a], g);
    const double h = 1e-6 * length;
    bool finite = true;
    for (int a = 0; a < k && finite; ++a) {
      m_.nodes[v] = x0 + B[a] * h;
      Vec3 ga;
      finite = std::isfinite(energy(v, delta, &ga));
      for (int b = 0; b < k; ++b) H(b, a) = (dot(B[b], ga) - gr[b]) / h;
    }
    m_.nodes[v] = x0;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    bool newton = false;
    if (finite) {
      Eigen::MatrixXd Hk = 0.5 * (H.topLeftCorner(k, k) + H.topLeftCorner(k, k).transpose());
      Eigen::LLT<Eigen::MatrixXd> llt(Hk);
      if (llt.info() == Eigen::Success) {
        d.head(k) = -llt.solve(gr.head(k));
        newton = d.head(k).dot(gr.head(k)) < 0;
      }
    }
    if (!newton) {
      double gn = gr.head(k).norm();
      if (!(gn > 0)) return false;
      d.head(k) = -gr.head(k) * (0.1 * length / gn);
    }
    Vec3 D{0, 0, 0};
    for (int a = 0; a < k; ++a) D += B[a] * d[a];
    double dn = norm(D);
    if (!(dn > 1e-7 * length)) return false;  // converged
    if (dn > length) D *= length / dn;  // never jump further than a local edge length
    for (double t = 1; t > 1e-3; t *= 0.5) {
      m_.nodes[v] = constrain(v, x0 + D * t);
      double E = energy(v, delta, nullptr);
      if (E < E0 && (!monotone || local(v).at_least(before)) && fits(face_misfit(v), misfit) && allowed(v, x0))
        return true;
    }
    m_.nodes[v] = x0;
    return false;
  }

  // Ascent on the soft minimum of v's scaled Jacobians; keeps a move only when the true
  // minimum increases.
  bool max_min_step(Index v, double length) {
    const Vec3 x0 = m_.nodes[v];
    const Local before = local(v);
    const double misfit = face_misfit(v);
    Vec3 g;
    soft_min_sj(v, 40.0, &g);
    Vec3 B[3];
    int k = basis(v, B);
    Vec3 D{0, 0, 0};
    for (int a = 0; a < k; ++a) D += B[a] * dot(B[a], g);
    double dn = norm(D);
    if (!(dn > 0)) return false;
    D *= 0.2 * length / dn;
    for (int it = 0; it < 5; ++it, D *= 0.5) {
      m_.nodes[v] = constrain(v, x0 + D);
      Local now = local(v);
      if (now.min_sj > before.min_sj + 1e-12 && now.at_least(before) && fits(face_misfit(v), misfit) &&
          allowed(v, x0))
        return true;
    }
    m_.nodes[v] = x0;
    return false;
  }

  // One Gauss-Seidel sweep of the optimisation smoother over the active nodes: those whose
  // hexes changed in the previous sweep (all at first). Returns how many nodes moved.
  Index optimize_sweep() {
    if (active_.empty()) active_.assign(m_.nodes.size(), 1);
    std::vector<char> next(m_.nodes.size(), 0);
    Index moved = 0;
    for (Index v = 0; v < m_.num_nodes(); ++v) {
      if (kind_[v] == 0 || !active_[v]) continue;
      const Vec3 x0 = m_.nodes[v];
      const double length = optimize_node(v);
      // Moves below 1e-6 of the local edge length do not reactivate the neighbourhood.
      if (!(norm(m_.nodes[v] - x0) > 1e-6 * length)) continue;
      ++moved;
      for (auto [h, i] : inc_[v])
        for (Index u : m_.hexes[h]) next[u] = 1;
    }
    active_ = std::move(next);
    return moved;
  }

  // Moves node v (untangling or smoothing); returns its local edge length.
  double optimize_node(Index v) {
    Local L = local(v);
    {
      if (!(L.length > 0)) return 0;
      if (L.min_det <= 0) {
        // Untangle: regularise the determinant (Escobar et al. 2003: delta^2 = eps (eps -
        // sigma_min) for sigma_min < eps), eps relative to the local frame volume.
        for (int it = 0; it < 3; ++it) {
          double eps = 1e-2 * L.length * L.length * L.length;
          double delta = L.min_det < eps ? std::sqrt(eps * (eps - L.min_det)) : 0.0;
          if (!newton_step(v, delta, L.length, false)) break;
          L = local(v);
          if (L.min_det > 0) break;
        }
      } else {
        newton_step(v, 0.0, L.length, true);
        for (int it = 0; it < 3; ++it)
          if (!max_min_step(v, L.length)) break;
      }
    }
    return L.length;
  }

  void laplacian_sweep() {
    std::vector<Vec3> next = m_.nodes;
    for (Index v = 0; v < m_.num_nodes(); ++v) {
      if (kind_[v] == 0 || nbrs_[v].empty()) continue;
      Vec3 c{0, 0, 0};
      for (Index u : nbrs_[v]) c += m_.nodes[u];
      next[v] = constrain(v, c / static_cast<double>(nbrs_[v].size()));
    }
    m_.nodes = std::move(next);
  }

 private:
  HexMesh& m_;
  const Projector& proj_;
  std::vector<std::vector<int>> surfaces_;
  std::vector<int> kind_;  // entity dimension of the node's move: 0 fixed .. 3 free
  std::vector<std::vector<Incidence>> inc_;
  std::vector<std::vector<Index>> nbrs_;
  mutable std::vector<double> sj_;
  mutable std::vector<Vec3> sjg_;
  std::vector<char> active_;
  double face_fit_ = 0;
  bool diag0_set_ = false;
  std::vector<std::vector<FaceAt>> faces_at_;  // per node, its boundary faces (with face_fit)
};

}  // namespace

SmoothReport smooth(HexMesh& mesh, const FaceLabels& labels, const Projector& targets,
                    const SmoothOptions& options) {
  if (options.iterations < 0)
    throw Error("smooth: iterations must be >= 0 (got " + std::to_string(options.iterations) +
                ")");
  SmoothReport rep;
  rep.before = summarize_quality(mesh);
  Smoother s(mesh, labels, targets, options.keep, options.face_fit);
  s.allow = options.allow;
  rep.nodes_by_dimension = s.by_dimension();
  rep.fixed_nodes = s.fixed();
  s.project_boundary();
  if (options.face_fit > 0)  // at most 20 sweeps of the misfit descent, before any quality move
    for (int it = 0; it < 20; ++it)
      if (s.fit_sweep() == 0) break;
  QualitySummary q = summarize_quality(mesh);
  // The best valid state seen (by the mesh's minimum scaled Jacobian, as
  // summarize_quality computes it): the per-node acceptance test computes the same
  // quantities in another order, so an accepted move can still lower the mesh minimum by
  // an ulp; ending on the best state makes "never decreases" exact.
  std::vector<Vec3> best = mesh.nodes;
  QualitySummary best_q = q;
  for (int it = 0; it < options.iterations; ++it) {
    bool tangled = q.min_jacobian <= 0;
    Index moved = 1;
    if (options.method == SmoothMethod::Laplacian) {
      s.laplacian_sweep();
    } else {
      moved = s.optimize_sweep();
    }
    ++rep.sweeps;
    rep.untangling_sweeps += tangled;
    QualitySummary n = summarize_quality(mesh);
    bool converged = moved == 0 || (n.min_jacobian > 0 &&
                     n.min_scaled_jacobian - q.min_scaled_jacobian < options.tolerance &&
                     n.mean_scaled_jacobian - q.mean_scaled_jacobian < options.tolerance);
    q = n;
    if (q.min_jacobian > 0 && (best_q.min_jacobian <= 0 || q.min_scaled_jacobian >= best_q.min_scaled_jacobian)) {
      best = mesh.nodes;
      best_q = q;
    }
    if (options.method == SmoothMethod::Optimize && converged) break;
  }
  if (best_q.min_jacobian > 0 && (q.min_jacobian <= 0 || q.min_scaled_jacobian < best_q.min_scaled_jacobian)) {
    mesh.nodes = std::move(best);
    q = best_q;
  }
  rep.after = q;
  return rep;
}

}  // namespace funsheet
