#pragma once
// The paper's Sect. 2.2 as checkers: capture of a surface by a primal sheet (Def. 9),
// fundamental chords (Def. 10), level 1/2/3 fun sheets (Defs. 11-13) and fundamental meshes
// (Def. 14). Each answer says why: which hexes are missing, repeated or crossed the wrong
// way. The formalisation and every interpretation choice are in spec/DEFINITIONS.md.
#include <array>
#include <string>
#include <vector>

#include "dual/sheets.hpp"
#include "fundamental/association.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

/// M = (H, F, E, N) with its dual (sheets, chords) and its association to G = (S, C, V):
/// what the definitions read, plus the hex sets they are stated on. References are kept:
/// the arguments must outlive it.
struct MeshOnModel {
  const HexMesh& mesh;
  const Topology& topo;
  const Sheets& sheets;
  const Chords& chords;
  const Association& assoc;

  /// Per surface s, the faces of s_M seen from their hex: (hex, local face). H_s of Def. 9 is
  /// the set of their hexes.
  std::vector<std::vector<HexFace>> surface_hexfaces;
  /// Per curve c and side i (surface assoc.curve_surfaces[c][i]), the faces F_Gi of Def. 10:
  /// faces on that surface with an edge on c, seen from their hex.
  std::vector<std::array<std::vector<HexFace>, 2>> curve_side_hexfaces;

  MeshOnModel(const HexMesh& m, const Topology& t, const Sheets& s, const Chords& c,
              const Association& a);
};

/// Why a set of hexes is or is not "in X exactly once, the right way" (Defs. 9 and 10).
struct LocalCheck {
  std::vector<Index> missing;      // hexes not in X at all (first condition)
  std::vector<Index> repeated;     // hexes in X two or three times (second condition)
  std::vector<Index> wrong_way;    // in X once, but not through the required direction
  bool ok() const { return missing.empty() && repeated.empty() && wrong_way.empty(); }
};

/// Def. 9 for one sheet P and surface s.
struct Capture {
  Index sheet = kNone;
  int surface = -1;
  Index hexes = 0;   // |H_s|
  bool captures = false;
  LocalCheck why;
  std::string reason() const;  // one line, empty when it captures
};

/// Def. 9: P captures s iff H_s is contained in P and P is simply connected locally to s:
/// every h in H_s lies in P exactly once, through the edge group transversal to its face(s)
/// on s (a hex with faces on s along two axes cannot satisfy this).
Capture captures(const MeshOnModel& g, Index sheet, int surface);

/// The only sheet that can capture s: the sheet through the first hex of H_s along the
/// group transversal to its face (a capturing sheet must contain that hex that way). Its
/// Capture says whether it does and why not. sheet = kNone when s has no face.
Capture capturing_sheet(const MeshOnModel& g, int surface);

/// The distinct sheets crossing the hexes of H_s transversally to s: {P} when P captures
/// s; several when s is only partially captured by each (paper Fig. 4b).
std::vector<Index> transversal_sheets(const MeshOnModel& g, int surface);

/// Def. 10 for curve c and its side i (surface curve_surfaces[c][i]).
struct ChordCapture {
  int curve = -1;
  int side = 0;
  int surface = -1;
  Index chord = kNone;  // the candidate chord (the only one that can be fundamental)
  Index hexes = 0;      // |H_c|
  bool fundamental = false;
  LocalCheck why;
  std::string reason() const;
};

/// Def. 10: chord k is fundamental for (c, s_i) iff H_c (the hexes having a face on s_i with
/// an edge on c) is contained in k and k is simply connected locally to c: every h in H_c is
/// in k exactly once, along the direction of its edge(s) on c.
ChordCapture is_fundamental_chord(const MeshOnModel& g, Index chord, int curve, int side);

/// The fundamental chords of c, one per side: the candidate chord through the first hex of
/// H_c along c, with whether it is fundamental and why not.
std::array<ChordCapture, 2> fundamental_chords(const MeshOnModel& g, int curve);
/// The candidate for one side (curve, surface) as in the paper's wording; surface must be
/// one of the curve's two surfaces.
ChordCapture fundamental_chords(const MeshOnModel& g, int curve, int surface);

/// The levels of one sheet (Defs. 11-13). A sheet may have several at once.
struct SheetLevels {
  std::vector<int> level1;  // surfaces for which it is a level 1 fun sheet (Def. 11)
  std::vector<int> level2;  // surfaces for which it is a level 2 fun sheet (Def. 12)
  std::vector<int> level3;  // curves for which it is a level 3 fun sheet (Def. 13)
  bool fun() const { return !level1.empty() || !level2.empty() || !level3.empty(); }
  /// The distinct levels, ascending (e.g. {1, 3}).
  std::vector<int> levels() const;
};

/// Everything Sect. 2.2 says about a mesh: per surface its capture, per curve its
/// fundamental chords and level 3 sheets, per sheet its levels.
struct FunSheetLevels {
  std::vector<Capture> surfaces;                  // capturing_sheet per surface
  std::vector<std::array<ChordCapture, 2>> curves;  // fundamental_chords per curve
  std::vector<std::vector<Index>> curve_level3;   // per curve, its level 3 sheets
  std::vector<SheetLevels> sheets;                // per sheet
};

/// Defs. 11-13 for every sheet:
/// - level 1 for s: P captures s and every hex of P \ H_s has a face on another surface that
///   P captures (equivalently, P is covered by the H_s' of the surfaces it captures);
/// - level 2 for s: P captures s and is not level 1;
/// - level 3 for c: some fundamental chord k of c (either side) has sheets {P, P2} with P2 a
///   level 1 or 2 fun sheet (for any surface): k is one of the chords along which P and P2
///   cross. When both of k's sheets are level 1/2, both are level 3 for c.
FunSheetLevels fun_sheet_levels(const MeshOnModel& g);
/// The levels of one sheet (computes all of them; use fun_sheet_levels for many).
SheetLevels fun_sheet_level(const MeshOnModel& g, Index sheet);

/// One reason a mesh is not fundamental, for a researcher to read.
struct Violation {
  std::string definition;  // e.g. "Def. 14 (1)", "Def. 9", "Def. 8"
  std::string entity;      // e.g. "surface 3", "curve 2 (surfaces 0, 3)"
  std::string reason;      // one line
};

struct FundamentalReport {
  bool fundamental = false;
  FunSheetLevels levels;
  std::vector<Violation> violations;
};

/// Def. 14: M is fundamental iff (1) every surface is captured by a level 1 or 2 fun sheet,
/// and (2) every curve is captured by level 3 fun sheets: for each of its two surfaces s_i
/// there is a fundamental chord of (c, s_i) that is the intersection of a level 3 sheet and
/// a level 1/2 sheet. A surface with no mesh face, or a curve with no edge, is a Def. 8
/// violation. A model with no surface cannot be checked (violation).
FundamentalReport is_fundamental(const MeshOnModel& g);

}  // namespace funsheet
