#pragma once
// Curve and vertex types of the paper's classification (Sect. 3.1), kept as data.
//
// A curve's type t in {1, 2, 3} is the number of hexahedra around it in the fundamental
// mesh: Type 1 = two level 1 fun sheets; Type 2 = one level 1 + two level 3; Type 3 = two
// level 2 + two level 3 (Fig. 13). A vertex type is a cyclic pattern of curve types: a
// vertex matches it when the types of its curves, read in their cyclic order around the
// outward normal, equal the pattern up to rotation and reflection. For 3-valent vertices
// every permutation is a rotation or a reflection, so (1,1,2) means "two Type 1 and one
// Type 2"; for 4-valent vertices (1,2,1,2) means "two opposite curves of Type 1 and the
// other two opposite curves of Type 2", as the paper words V4A, V4B and V4C.
#include <map>
#include <string>
#include <vector>

namespace funsheet::classify {

/// Which table of valid vertex configurations is used.
enum class Rules {
  paper,    // the nine types of Sect. 3.1: V3A..V3D, V4A..V4E
  derived,  // every configuration realizable by a vertex link (see derived_vertex_types)
};

struct VertexType {
  std::string name;          // "V4A", or "V3(1,1,3)" for a derived type outside the paper
  std::vector<int> pattern;  // cyclic pattern of curve types
  int hexes = 0;             // fewest hexahedra at the vertex realizing it (derived); 0 = unknown
};

/// The paper's nine vertex types, in the paper's order (Sect. 3.1).
const std::vector<VertexType>& paper_vertex_types();

/// The derived table for valence n (computed on first use, then cached; n <= kMaxDerivedValence).
/// A configuration (t_1..t_n) is derived when the vertex link admits a triangulation with:
///  - the link polygon: one corner per curve (cyclic order), one side per surface; a side
///    may be subdivided by extra link vertices (mesh edges lying in that surface);
///  - one triangle per hexahedron at the vertex; a proper simplicial complex (no two hexes
///    share two faces, no two faces share two edges); interior link vertices are interior
///    mesh edges (any number of hexes around them);
///  - corner i in exactly t_i triangles (t_i hexes around curve i);
///  - every subdividing vertex in exactly 2 triangles (a mesh edge inside a planar surface
///    has 2 hexes around it);
///  - capture (Def. 9, locally): the triangles on one side all share one apex, i.e. the
///    hexes with a face on a surface all lie in the sheet of one mesh edge at the vertex.
/// Found by exhaustive search over triangulations with at most max_hexes(n) triangles.
const std::vector<VertexType>& derived_vertex_types(int valence);
// Valence 7 takes about 1 s to derive, 8 about 9 s (one search per subdivision orbit).
inline constexpr int kMaxDerivedValence = 8;
/// The bound on the number of hexahedra (link triangles) used by the derivation.
int derived_max_hexes(int valence);

/// The table in use for a vertex of this valence (empty when none applies).
const std::vector<VertexType>& vertex_types(Rules rules, int valence);

/// True when `types` (cyclic order) equals `pattern` up to rotation and reflection.
bool cyclic_match(const std::vector<int>& pattern, const std::vector<int>& types);
/// The lexicographically smallest rotation/reflection (the canonical form of a cyclic pattern).
std::vector<int> canonical_cyclic(const std::vector<int>& types);
/// Every rotation/reflection of a cyclic pattern, without duplicates.
std::vector<std::vector<int>> cyclic_variants(const std::vector<int>& pattern);

/// The type matched by a vertex whose curves (cyclic order) have these types, or nullptr.
const VertexType* match_vertex_type(Rules rules, const std::vector<int>& types);

/// "(1,2,1,2)".
std::string pattern_string(const std::vector<int>& p);

}  // namespace funsheet::classify
