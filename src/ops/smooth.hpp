#pragma once
// Smoothing and untangling (paper step 6, docs/operations.md: positions after pillowing and extraction
// are poor, so untangling is part of the pipeline). Nodes move within their geometric entity
// (ops/node_entities.hpp): vertices fixed, curve nodes along their curve, surface nodes on
// their surface, projected onto the targets of a Projector.
//
// Method Optimize (default), per node, Gauss-Seidel sweeps over the nodes:
//  - a node with an inverted incident frame (a corner or centre frame of Verdict's scaled
//    Jacobian with det <= 0) is untangled: one Newton step with backtracking on
//      E(x) = sum over its frames of |S|_F^2 / (3 h(det S)^(2/3)),
//      h(s) = (s + sqrt(s^2 + 4 delta^2)) / 2,
//    the mean-ratio energy with the regularised determinant of Escobar et al. ("Simultaneous
//    untangling and smoothing of tetrahedral meshes", 2003) applied to the hex corner frames;
//    delta > 0 only while the node's frames are inverted, so E is finite across inversion.
//  - a node whose frames are all positive is smoothed: a Newton step on E with delta = 0
//    (a barrier at det = 0), then steps of ascent on a soft minimum of the scaled Jacobians
//    of its frames. A move is kept only when it improves, lexicographically, (the minimum,
//    the sum) of the scaled Jacobians of the node's hexes: the minimum must not decrease,
//    and the sum may decrease only when the minimum increases. So on a valid mesh the mesh
//    minimum never decreases, and the mean only decreases to raise a minimum.
// Method Laplacian: each free node moves to the mean of its edge neighbours in its entity
// (then projected), all nodes at once; no quality guarantee (the paper's smoother).
#include <functional>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "ops/projection.hpp"
#include "ops/quality.hpp"

namespace funsheet {

enum class SmoothMethod { Optimize, Laplacian };

struct SmoothOptions {
  SmoothMethod method = SmoothMethod::Optimize;
  int iterations = 100;     // at most this many sweeps
  double tolerance = 1e-4;  // Optimize stops when a sweep improves min and mean SJ by less
  /// Boundary nodes whose entity (its sorted surface labels, ops/node_entities.hpp) this
  /// says yes to stay where they are, as the vertices do (e.g. the nodes on curved surfaces
  /// and curves of a refined mesh, already placed on them). Empty: none.
  std::function<bool(const std::vector<int>& entity)> keep;
  /// When set: a move of node v (now at its new position in the mesh) from `from` is kept
  /// only if this says yes (e.g. ops/bends.hpp's BendGuard: no curve node slides to beside a
  /// bend of its curve).
  std::function<bool(Index v, const Vec3& from)> allow;
  /// When > 0: boundary nodes are first moved along their entity until every boundary face
  /// at them has its centroid within face_fit x its longer diagonal (as it was before those
  /// moves) of the face's surface; then a move of a boundary node is kept only if every face
  /// at it stays within face_fit of its surface, or no farther off than before. A coarse
  /// block face is a chord of a curved surface; the association admits it up to 0.3
  /// (fundamental/association.cpp, kChord), and quality alone may slide its corners along a
  /// curve until it spans the curve's whole bend.
  double face_fit = 0;
};

struct SmoothReport {
  QualitySummary before, after;
  int sweeps = 0;             // sweeps done
  int untangling_sweeps = 0;  // of which with inverted frames present
  /// Nodes per entity dimension: [0] vertices (fixed), [1] curve, [2] surface, [3] volume.
  std::array<Index, 4> nodes_by_dimension{};
  Index fixed_nodes = 0;      // vertices, and nodes on a curve the targets do not have
};

/// Smooths `mesh` in place. `labels` are the face labels (surface ids on every boundary
/// face; see node_surface_labels); `targets` the projection targets for them (e.g.
/// Projector::from_mesh of the unsmoothed mesh, or from_brep). Boundary nodes are first
/// projected onto their entity. Throws Error when a surface label has no target surface.
SmoothReport smooth(HexMesh& mesh, const FaceLabels& labels, const Projector& targets,
                    const SmoothOptions& options = {});

}  // namespace funsheet
