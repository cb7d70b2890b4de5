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

/// Keeps the smoothing from sliding block nodes out of the bends again (quality, measured on
/// straight blocks, slides them out): whether a curve node at `at` would be beside a bend
/// (the rule's pattern: one of its edges along the curve turns >= min_turning_deg with half of
/// it within near_end of the node, its other edge < straight_deg), or off one (`off_bend`).
/// A move that puts a node off a bend is refused (SmoothOptions::allow, `allows`).
///
/// Built once per mesh (its block edges along curves, the curves' polylines); `targets` must
/// outlive it.
class BendGuard {
 public:
  BendGuard(const HexMesh& mesh, const FaceLabels& labels, const BRep& model, const Projector& targets,
            const BendOptions& options = {});
  /// Whether curve node v at `at` is beside a bend: the pattern move_nodes_into_bends acts on.
  bool beside_bend(const HexMesh& mesh, Index v, const Vec3& at) const;
  /// Whether curve node v at `at` is off a bend it should be in: on a curve with straight
  /// stretches (longer than a sixth of it: a rounded rectangle, not a faceted circle), one of
  /// its edges along the curve turns >= min_turning_deg with half of it within near_end of the
  /// node, and its other edge turns less than half as much (beside_bend's pattern, the other
  /// edge not straight but short of its share: a node slid from a rounded corner's middle
  /// onto the side next to it, with the next corner's half on its other edge).
  bool off_bend(const HexMesh& mesh, Index v, const Vec3& at) const;
  /// Whether the smoothing may keep v's move (v now at its new place) from `from`: it does
  /// not put v off a bend when it was not (a node that step 5 put in a bend, BendPlacement,
  /// stays there; evenly spread nodes on circles move freely).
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
/// then carries the whole corner. Where the curve has straight stretches (BendGuard::off_bend)
/// and turns at least min_turning_deg over the run, the node goes where half of that turning
/// is reached: its two edges share the corner. On a circle the mean is kept (the holes of
/// scripts/measure-holes: placed at the quarter's middle, a blind hole's rim nodes smoothed
/// to min scaled Jacobian 0.24).
class BendPlacement {
 public:
  explicit BendPlacement(const BRep& model, const BendOptions& options = {});
  /// The point where half the turning over `run` (points on the curve between surfaces s0
  /// and s1) is reached, or nothing when the run turns less than min_turning_deg or the
  /// curve has no straight stretch.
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
