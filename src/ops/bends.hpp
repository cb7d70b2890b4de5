#pragma once
// Block nodes moved into the bends of their curves (paper step 6: smooth the blocks on the
// model; docs/generator.md, "Step 6").
//
// After step 5 a block node on a curve sits where the sheets that survive cross the curve,
// which need not be where the curve bends. A curve that turns sharply but smoothly (a pocket's
// rounded rectangle, merged into one closed curve because its lines and arcs meet tangentially)
// can then have a block edge whose chord cuts a whole corner: the curve runs straight from the
// edge's end p, turns 90 degrees within a short arc, and runs on to q. The block faces at p
// then cover the corner, and no smoothing along the curve untangles them, since moving p
// towards the corner only makes its faces longer. A node in the bend splits the turning
// between its two edges (pythonocc's sample part: one inverted block without it, none with).
//
// The rule: a block edge (p, q) along a curve whose polyline turns at least `min_turning_deg`
// between p and q, with half of that turning reached within the first `near_end` of its arc
// length from p, while p's other edge along the curve turns less than `straight_deg`, has
// p moved to where half of the turning is reached, if that lowers the larger turning of p's
// two edges. Vertices stay. Circles whose nodes are spread evenly (the axial cuts'), and
// nodes already in their bends, do not move.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet {

struct BRep;
class Projector;

struct BendOptions {
  double min_turning_deg = 60;
  double near_end = 1.0 / 3;
  double straight_deg = 30;
};

struct BendMove {
  Index node = kNone;
  Vec3 from, to;
  double turning_deg = 0;  // of the edge whose bend the node moved into, before the move
};

/// Keeps the smoothing from sliding block nodes out of the bends again: whether a curve node
/// at `at` would be beside a bend (the rule's pattern: one of its edges along the curve turns
/// >= min_turning_deg with half of it within near_end of the node, its other edge < straight_deg).
/// A move that puts a node beside a bend is refused (SmoothOptions::allow).
///
/// Built once per mesh (its block edges along curves, the curves' polylines); `targets` must
/// outlive it.
class BendGuard {
 public:
  BendGuard(const HexMesh& mesh, const FaceLabels& labels, const BRep& model, const Projector& targets,
            const BendOptions& options = {});
  bool beside_bend(const HexMesh& mesh, Index v, const Vec3& at) const;
  /// The larger turning (degrees) of curve node v's two block edges along its curve were it
  /// at `at`; 0 for a node that is not on one curve with two edges along it.
  double larger_turning(const HexMesh& mesh, Index v, const Vec3& at) const;
  /// Whether the smoothing may keep v's move (v now at its new place) from `from`: it does
  /// not put v beside a bend that it was not beside, and it does not raise the larger turning
  /// of v's two edges past both min_turning_deg and what it was (a node that step 5 put in a
  /// bend, ops/bends.hpp BendPlacement, stays in it).
  bool allows(const HexMesh& mesh, Index v, const Vec3& from) const;
  /// The rule above on `mesh` (the mesh it was built for), projected onto the targets' curves.
  std::vector<BendMove> move_nodes_into_bends(HexMesh& mesh) const;

 private:
  struct CurveEdges;
  std::shared_ptr<const CurveEdges> edges_;
  const Projector* targets_;
  BendOptions options_;
};

/// Where step 5 puts a block node that stands for a run of mesh nodes along a curve (the
/// nodes between two sheets that survive, merged by the contraction: ops/extract_sheets.hpp,
/// ContractOptions::place_run). Their mean lies beside the bend when the run rounds a corner
/// (a pocket's rounded rectangle between two axial cuts), and one of the node's block edges
/// then carries the whole corner. Where the curve turns at least min_turning_deg over the
/// run, the node goes where half of that turning is reached: its two edges share the corner.
class BendPlacement {
 public:
  explicit BendPlacement(const BRep& model, const BendOptions& options = {});
  /// The point where half the turning over `run` (points on the curve between surfaces s0
  /// and s1) is reached, or nothing when the run turns less than min_turning_deg.
  std::optional<Vec3> bend_of_run(int s0, int s1, std::span<const Vec3> run) const;

 private:
  struct Curves;
  std::shared_ptr<const Curves> curves_;
  BendOptions options_;
};

/// Moves curve nodes of `mesh` (entities from `labels`, ops/node_entities.hpp) into the
/// bends of `model`'s curves, projected onto `targets`' curves; returns the moves.
std::vector<BendMove> move_nodes_into_bends(HexMesh& mesh, const FaceLabels& labels, const BRep& model,
                                            const Projector& targets, const BendOptions& options = {});

}  // namespace funsheet
