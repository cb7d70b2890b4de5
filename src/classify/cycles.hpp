#pragma once
// Cycles of Type 2 curves, their closing virtual curves, cut surfaces and the list of fun
// sheets to insert (paper Sect. 3.2 and Sect. 3.3 step 4).
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "classify/classify.hpp"

namespace funsheet::classify {

/// A chain of Type 2 curves through vertices. At a vertex of even valence a Type 2 curve
/// continues through the opposite curve when that one is Type 2 too (V4A/V4C: the two
/// opposite Type 2 curves; V4D: two chains cross); otherwise the chain ends there.
struct Cycle {
  std::vector<int> vertices;  // BRep vertex ids along the chain (closed: first not repeated)
  std::vector<int> curves;    // curves[k] joins vertices[k] and vertices[k+1 (mod n)]
  bool closed = false;        // closed by Type 2 curves alone
  int virtual_curve = -1;     // the virtual curve closing an open chain, if any
  int cut = -1;               // its cut surface (cuts index), -1 if none could be computed
};

/// The closure of an open chain (Sect. 3.3 step 4): a straight segment on a planar surface
/// holding both ends (kind "surface"), or the section of the chain's plane (kind "plane").
struct VirtualCurve {
  int cycle = -1;
  std::array<int, 2> vertices{-1, -1};  // the chain's ends (BRep vertex ids)
  std::string kind;                     // "surface" or "plane"
  int surface = -1;                     // kind "surface": the surface it lies on
};

/// A planar cut polygon inside the solid.
struct Cut {
  std::string kind;   // "cycle": bounded by a closed cycle; "extension": a surface's plane
                      // continued into the volume beyond a Type 3 curve; "axial": a plane
                      // through the axis of circles (add_axial_cuts)
  int cycle = -1;     // kind "cycle"
  int surface = -1;   // kind "extension": the surface continued
  int curve = -1;     // kind "extension": the Type 3 curve it starts from
  Vec3 normal;        // unit normal of its plane ("+" side); extension: the surface's outward normal
  double offset = 0;  // plane: dot(normal, x) = offset
  std::vector<std::vector<Vec3>> polygons;  // outer boundaries, in the plane
  /// A curved surface's extension (ruled: not one plane): each polygon's own "+" normal;
  /// empty for a planar cut (all polygons in the plane of `normal`, `offset`).
  std::vector<Vec3> polygon_normals;
  std::string problem;                      // non-empty when the cut is not usable
  std::vector<int> curves;                  // kind "axial": the circles whose axis it holds; kind
                                            // "extension" of several coplanar surfaces: every
                                            // Type 3 curve it starts from
  std::string reason;                       // kind "axial": why it is planned, one line
  /// Kind "extension": the cut whose polygons these are, facing the other way (two surfaces
  /// on one plane, facing each other, whose continuations cover the same region): its own
  /// sheet, pillowed on the other side of the same faces; -1 when it has faces of its own.
  int faces_of = -1;
};

/// A fun sheet to insert, described by the quad surface it is pillowed from. Level 0: a
/// planned sheet with no level of its own (an axial cut's, add_axial_cuts).
struct FunSheet {
  int level = 1;
  std::vector<int> surfaces;  // boundary surfaces (levels 1, 2)
  std::vector<int> cuts;      // cut polygons (level 2: its extensions; level 3: the one cut)
  std::string side;           // "inside" (into the solid), or "+"/"-" of the cut's normal
};

struct Decomposition {
  std::vector<Cycle> cycles;
  std::vector<VirtualCurve> virtual_curves;
  std::vector<Cut> cuts;
  std::vector<FunSheet> fun_sheets;
  std::vector<std::string> problems;  // cycles that could not be closed or cut, ...
  /// Concave curves not of Type 2 along which the section closing an open cycle (kind
  /// "plane") runs, the plane bisecting their dihedral angle: the virtual curve is then that
  /// model curve, split into two hexes by the cut, i.e. of Type 2 (see classify()).
  std::vector<int> closure_curves;
};

/// Chains the Type 2 curves of `types` into cycles.
std::vector<Cycle> type2_cycles(const BRep& brep, const CurveTypes& types);

/// Cycles, virtual curves, cuts (exact CGAL sections) and fun sheets. A cycle's cut lies in
/// the plane of its points: the polygon it bounds (closed, or closed by a virtual curve on a
/// surface) or the section parts adjacent to its curves (closed by planes); a straight chain
/// (e.g. a single curve) is cut by the plane through it bisecting its dihedral angle.
///  level 1: each connected set of surfaces glued across Type 2 curves (side "inside")
///           that touches no Type 3 curve;
///  level 2: such a set touching Type 3 curves, with the extension cuts of its surfaces
///           (side "inside", continued on the "-" side of each extension);
///  level 3: two per cycle cut (sides "+" and "-"), one per extension cut (side "+");
/// then the axial cuts (add_axial_cuts).
Decomposition decompose(const BRep& brep, const CurveTypes& types);



namespace detail {
// cuts.cpp (CGAL, exact): the parts of a plane's section of the solid.
struct Section {
  std::vector<std::vector<Vec3>> polygons;
  std::string problem;
};
/// The solid the sections are taken of: the model made exactly planar, triangulated, with
/// its inside test (cuts.cpp). Built once per decomposition and shared by its sections.
class Solid {
 public:
  explicit Solid(const BRep& brep);
  ~Solid();
  Solid(const Solid&) = delete;
  Solid& operator=(const Solid&) = delete;
  struct Impl;
  const Impl& impl() const { return *impl_; }
  /// The model's points on their planes (exact_planar's, rounded to doubles): a point on an
  /// axial plane has there the coordinates of the plane's other points.
  const std::vector<Vec3>& planar_points() const;

 private:
  std::unique_ptr<Impl> impl_;
};
/// Plane through the three points. Selects the parts of plane ∩ interior(solid) lying inside
/// the simple polygon `boundary` (its points on the plane); a problem when a part of that
/// polygon lies outside the solid.
Section section_inside_polygon(const Solid& solid, const std::array<Vec3, 3>& plane,
                               const std::vector<Vec3>& boundary);
/// Plane through the three points. Selects the connected parts of plane ∩ interior(solid)
/// adjacent to one of the seed segments; the lines where the `blockers` planes cross the
/// plane bound those parts too.
/// With `side` (a point and a direction in the plane), only the parts on its side: a blocker
/// through the point must then separate the sides.
Section section_at_segments(const Solid& solid, const std::array<Vec3, 3>& plane,
                            const std::vector<std::array<Vec3, 2>>& seeds,
                            const std::vector<std::array<Vec3, 3>>& blockers = {},
                            const std::array<Vec3, 2>* side = nullptr);
/// Whether p lies strictly inside the solid.
bool inside(const Solid& solid, const Vec3& p);
/// The extension of curved surface s beyond the Type 3 curve c (ruled_extension.cpp): the
/// surface swept from each curve point along its tangent direction normal to the curve (away
/// from s) to where that ruling leaves the solid, given as triangles with their "+" normals
/// (s's outward side). A problem when the rulings leave the solid through more than one
/// surface or a curved one, or when an open curve's first or last ruling does not run along
/// the boundary.
struct RuledExtension {
  std::vector<std::vector<Vec3>> polygons;
  std::vector<Vec3> normals;
  std::string problem;
};
RuledExtension ruled_extension(const BRep& b, const Solid& solid, int s, int c, double tol);
/// The plane tangent to curved surface s all along the straight curve c, where it is one
/// plane (a cylinder's or a cone's generator; an extruded profile's curved wall at a straight
/// edge): the surface's extension beyond c is then planar, taken as the plane's section like
/// a planar surface's. `normal` is s's outward normal there, `ruling` the direction in the
/// plane normal to c, away from s. False when c is not straight or the tangent plane turns.
struct TangentPlane {
  std::array<Vec3, 3> plane;
  Vec3 normal, ruling;
};
bool tangent_plane_along(const BRep& b, int s, int c, double tol, TangentPlane& out);
/// Plane through the three points: every part of plane ∩ interior(solid). `exact`: the
/// plane through the points themselves, not through the model points they are near.
Section section_all(const Solid& solid, const std::array<Vec3, 3>& plane, bool exact = false);
/// The cut of a cycle that is not planar (Sect. 3.3 step 4; the paper's sheets are discrete
/// in the THex mesh, only their topology counts after step 5): a triangulated surface
/// spanning the closed polygon `boundary`, made of the constrained Delaunay triangulation of
/// its projection onto its mean plane (Newell's normal), with interior points lifted by a
/// discrete harmonic extension of the polygon (about minimal). A problem when the projection
/// is not simple, or the surface leaves the solid or meets its boundary away from the polygon.
struct SpanningSurface {
  std::vector<std::vector<Vec3>> triangles;
  std::vector<Vec3> normals;  // each triangle's "+" normal, all on the side of `normal`
  Vec3 normal;                // the mean plane's normal
  std::string problem;
};
/// `place`, when given, moves the interior points after the harmonic extension (onto the
/// continuation of a curved surface: a boss's base).
SpanningSurface spanning_surface(const Solid& solid, const std::vector<Vec3>& boundary,
                                 const std::function<Vec3(const Vec3&)>& place = {});
/// Whether the straight segment a-b lies on surface s (inside its polygons).
bool segment_on_surface(const BRep& brep, int s, const Vec3& a, const Vec3& b);
}  // namespace detail

/// The sheets that fun sheets alone do not provide (not in the paper; docs/models.md,
/// "CAD parts"). A circle (a closed curve without vertices: a cylinder's rim, a hole's edge) bounds
/// surfaces that have no corner there, so the fun sheets along them have no triple
/// intersections and no hex stays between them: a cylinder's three level 1 sheets contract to
/// nothing. For every axis of circles (coaxial circles share one), two perpendicular planes
/// through it are cut through the solid (their whole section, every part), and each is pillowed
/// from its "+" side as one planned sheet (FunSheet level 0, cut kind "axial"): the O-grid. The
/// planes are find_axial_planes' (model/read_model.hpp): the first one's normal is the first
/// planar surface normal perpendicular to the axis (a part's own directions: the plate's sides
/// for a hole through it), else the direction from the circle's centre to its first point. A
/// CAD part brings the planes its facets were imprinted with (BRep::axial_planes), and each is
/// cut exactly, along the facets' edges on its lines.
void add_axial_cuts(const BRep& brep, const detail::Solid& solid, Decomposition& d);

}  // namespace funsheet::classify
