// Defs. 11-13: the fun sheets to insert, by level, from the glued surface sets and the cuts.
#include <algorithm>

#include "classify/decompose.hpp"

namespace funsheet::classify::parts {
namespace {

/// Whether two cuts have at least two corners in common (within tol).
bool share_an_edge(const Cut& a, const Cut& c, double tol) {
  int common = 0;
  for (const auto& pa : a.polygons)
    for (const Vec3& p : pa) {
      bool in = false;
      for (const auto& pc : c.polygons)
        for (const Vec3& q : pc) in = in || norm(p - q) <= tol;
      common += in;
    }
  return common >= 2;
}

bool usable_extension(const Cut& c) { return c.kind == "extension" && c.problem.empty(); }

/// Whether another cut lies on the faces of cut k, or k on another's (Cut::faces_of): two
/// surfaces on one plane, facing each other, continued over the same region. Each one's
/// level 2 sheet then runs on the other's "+" side and reaches the other's Type 3 curve
/// there, where it is the level 3 sheet that curve needs ("locally to a curve, it is
/// impossible to distinguish a level 3 from a level 2 fun sheet", Sect. 3.1): such a cut
/// has no level 3 sheet of its own.
bool faces_shared(const Decomposition& d, std::size_t k) {
  if (d.cuts[k].faces_of >= 0) return true;
  return std::any_of(d.cuts.begin(), d.cuts.end(), [&](const Cut& c) { return c.faces_of == static_cast<int>(k); });
}

}  // namespace

void level12_sheets(const Context& x, UnionFind& glued, const std::vector<std::vector<int>>& extensions,
                    Decomposition& d) {
  const std::size_t n = x.b.surfaces.size();
  for (std::size_t s = 0; s < n; ++s) {
    if (glued.find(s) != static_cast<Index>(s)) continue;
    FunSheet f;
    for (std::size_t s2 = 0; s2 < n; ++s2)
      if (glued.find(s2) == static_cast<Index>(s)) {
        f.surfaces.push_back(static_cast<int>(s2));
        for (int e : extensions[s2])
          if (d.cuts[e].problem.empty() && std::find(f.cuts.begin(), f.cuts.end(), e) == f.cuts.end())
            f.cuts.push_back(e);
      }
    f.level = f.cuts.empty() ? 1 : 2;
    f.side = "inside";
    d.fun_sheets.push_back(std::move(f));
  }
}

void level3_sheets(const Context& x, UnionFind& glued, Decomposition& d) {
  // Extensions of one glued set that meet along an edge inside the volume (they stopped at
  // each other's planes: a sheet wrapping around a concave Type 2 curve's line, the tube
  // under a pocket) are one sheet.
  const std::size_t K = d.cuts.size();
  UnionFind joined(K);
  for (std::size_t i = 0; i < K; ++i)
    for (std::size_t j = i + 1; j < K; ++j) {
      const Cut &a = d.cuts[i], &c = d.cuts[j];
      if (usable_extension(a) && usable_extension(c) && glued.find(a.surface) == glued.find(c.surface) &&
          share_an_edge(a, c, x.tol))
        joined.join(i, j);
    }
  for (std::size_t k = 0; k < K; ++k) {
    const Cut& cut = d.cuts[k];
    if (!cut.problem.empty()) continue;
    if (cut.kind == "cycle") {
      d.fun_sheets.push_back({3, {}, {static_cast<int>(k)}, "+"});
      d.fun_sheets.push_back({3, {}, {static_cast<int>(k)}, "-"});
    } else if (joined.find(k) == static_cast<Index>(k)) {
      FunSheet f{3, {}, {}, "+"};
      for (std::size_t k2 = k; k2 < K; ++k2)
        if (usable_extension(d.cuts[k2]) && joined.find(k2) == static_cast<Index>(k) && !faces_shared(d, k2))
          f.cuts.push_back(static_cast<int>(k2));
      if (!f.cuts.empty()) d.fun_sheets.push_back(std::move(f));
    }
  }
}

}  // namespace funsheet::classify::parts
