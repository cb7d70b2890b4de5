// Initial types, vertex validity and the paper's greedy (Sect. 3.3).
#include "classify/classify.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace funsheet::classify {

CurveTypes initial_types(const BRep& b) {
  CurveTypes t(b.curves.size());
  for (std::size_t c = 0; c < b.curves.size(); ++c) t[c] = b.curves[c].convex ? 1 : 3;
  return t;
}

std::vector<int> allowed_types(const BRep& b, int c) {
  if (b.curves[c].convex) return {1, 2, 3};
  return {2, 3};
}

std::vector<int> buildable_types(const BRep& b, int c) {
  if (b.curves[c].convex) return {1, 2};
  return {2, 3};
}

std::vector<int> curve_domain(const BRep& b, int c, Domain d) {
  return d == Domain::table ? allowed_types(b, c) : buildable_types(b, c);
}

const char* domain_name(Domain d) { return d == Domain::table ? "table" : "buildable"; }

Domain parse_domain(const std::string& name) {
  if (name == "table") return Domain::table;
  if (name == "buildable") return Domain::buildable;
  throw Error("unknown type domain '" + name + "' (table or buildable)");
}

bool in_domain(const BRep& b, const CurveTypes& t, Domain d) {
  for (std::size_t c = 0; c < t.size(); ++c) {
    const auto dom = curve_domain(b, static_cast<int>(c), d);
    if (std::find(dom.begin(), dom.end(), t[c]) == dom.end()) return false;
  }
  return true;
}

std::vector<int> vertex_pattern(const BRep& b, int v, const CurveTypes& types) {
  std::vector<int> p;
  for (int c : b.vertices[v].curves) p.push_back(types[c]);
  return p;
}

const VertexType* vertex_type(const BRep& b, int v, const CurveTypes& types, Rules rules) {
  return match_vertex_type(rules, vertex_pattern(b, v, types));
}

std::vector<int> invalid_vertices(const BRep& b, const CurveTypes& types, Rules rules) {
  std::vector<int> out;
  for (std::size_t v = 0; v < b.vertices.size(); ++v)
    if (!vertex_type(b, static_cast<int>(v), types, rules)) out.push_back(static_cast<int>(v));
  return out;
}

long angle_cost_milli(const BRep& b, int c, int t) {
  return std::lround(std::abs(b.curves[c].dihedral_deg / t - 90.0) * 1000.0);
}

double objective_cost(const BRep& b, const CurveTypes& types, Objective o) {
  if (o == Objective::none) return 0;
  if (o == Objective::changes) return count_changes(types, initial_types(b));
  long s = 0;
  for (std::size_t c = 0; c < types.size(); ++c) s += angle_cost_milli(b, static_cast<int>(c), types[c]);
  return s / 1000.0;
}

int count_changes(const CurveTypes& a, const CurveTypes& b) {
  int n = 0;
  for (std::size_t c = 0; c < a.size() && c < b.size(); ++c) n += a[c] != b[c];
  return n;
}

namespace {
std::pair<Index, Index> curve_ends(const BRep& b, int c) {
  const auto& pts = b.curves[c].points;
  if (pts.empty()) return {kNone, kNone};
  if (b.curves[c].vertices[0] < 0) return {pts.front(), pts.front()};
  return {std::min(pts.front(), pts.back()), std::max(pts.front(), pts.back())};
}
}  // namespace

std::string curve_name(const BRep& b, int c) {
  auto [p, q] = curve_ends(b, c);
  if (b.curves[c].vertices[0] < 0) return "[" + std::to_string(p) + "]";
  return "[" + std::to_string(p) + "," + std::to_string(q) + "]";
}

std::string describe_vertex(const BRep& b, int v, const CurveTypes& types, Rules rules) {
  if (const VertexType* t = vertex_type(b, v, types, rules)) return t->name;
  return "invalid " + pattern_string(vertex_pattern(b, v, types));
}

GreedyResult solve_greedy(const BRep& b, Rules rules) {
  GreedyResult r;
  r.types = initial_types(b);
  CurveTypes& types = r.types;
  const int nv = static_cast<int>(b.vertices.size());
  auto valid = [&](int v) { return vertex_type(b, v, types, rules) != nullptr; };

  // Vi in input-point order.
  std::vector<int> order(nv);
  for (int v = 0; v < nv; ++v) order[v] = v;
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return b.vertices[x].point < b.vertices[y].point; });
  std::vector<int> queue;
  for (int v : order)
    if (!valid(v)) queue.push_back(v);
  r.initial_queue = queue;

  std::set<CurveTypes> seen;
  const std::size_t max_steps = 10 * (b.curves.size() + b.vertices.size()) + 10;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.erase(queue.begin());
    if (valid(v)) continue;
    if (r.trace.size() >= max_steps) {
      r.failure = "greedy stopped after " + std::to_string(max_steps) + " steps";
      return r;
    }
    if (!seen.insert(types).second) {
      r.failure = "greedy loops: the assignment repeats when fixing vertex at point " +
                  std::to_string(b.vertices[v].point);
      return r;
    }
    // Distinct curves of v, and every assignment of them within allowed_types.
    std::vector<int> cs = b.vertices[v].curves;
    std::sort(cs.begin(), cs.end());
    cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
    std::vector<std::vector<int>> dom;
    for (int c : cs) dom.push_back(allowed_types(b, c));
    // Neighbours whose validity a change can affect.
    std::vector<int> nbrs;
    for (int c : cs)
      for (int w : b.curves[c].vertices)
        if (w >= 0 && w != v) nbrs.push_back(w);
    std::sort(nbrs.begin(), nbrs.end());
    nbrs.erase(std::unique(nbrs.begin(), nbrs.end()), nbrs.end());
    std::vector<char> was_valid(nbrs.size());
    for (std::size_t i = 0; i < nbrs.size(); ++i) was_valid[i] = valid(nbrs[i]);

    using Key = std::tuple<int, int, long, std::vector<std::tuple<Index, Index, int, int>>>;
    bool have = false;
    Key best;
    std::vector<int> best_assign;
    std::vector<int> idx(cs.size(), 0);
    const CurveTypes saved = types;
    for (;;) {
      for (std::size_t k = 0; k < cs.size(); ++k) types[cs[k]] = dom[k][idx[k]];
      if (valid(v)) {
        int changed = 0;
        long angle = 0;
        std::vector<std::tuple<Index, Index, int, int>> lex;
        for (int c : cs)
          if (types[c] != saved[c]) {
            ++changed;
            angle += angle_cost_milli(b, c, types[c]);
            auto [p, q] = curve_ends(b, c);
            lex.emplace_back(p, q, types[c], c);
          }
        std::sort(lex.begin(), lex.end());
        int broken = 0;
        for (std::size_t i = 0; i < nbrs.size(); ++i) broken += was_valid[i] && !valid(nbrs[i]);
        Key key{changed, broken, angle, lex};
        if (!have || key < best) {
          have = true;
          best = key;
          best_assign.clear();
          for (int c : cs) best_assign.push_back(types[c]);
        }
      }
      std::size_t k = 0;
      while (k < cs.size() && ++idx[k] == static_cast<int>(dom[k].size())) idx[k++] = 0;
      if (k == cs.size()) break;
    }
    types = saved;
    if (!have) {
      r.failure = "vertex at point " + std::to_string(b.vertices[v].point) + " (valence " +
                  std::to_string(b.vertices[v].curves.size()) +
                  ") matches no vertex type whatever its curves' types";
      return r;
    }
    GreedyStep step;
    step.vertex = v;
    step.before = vertex_pattern(b, v, types);
    for (const auto& [p, q, t, c] : std::get<3>(best)) step.changes.push_back({c, saved[c], t});
    for (std::size_t k = 0; k < cs.size(); ++k) types[cs[k]] = best_assign[k];
    step.type = vertex_type(b, v, types, rules)->name;
    step.newly_invalid = std::get<1>(best);
    // Propagation: the other ends of the changed curves, now invalid, go to the front.
    std::vector<int> front;
    for (const auto& ch : step.changes)
      for (int w : b.curves[ch.curve].vertices)
        if (w >= 0 && w != v && !valid(w) && std::find(front.begin(), front.end(), w) == front.end())
          front.push_back(w);
    for (int w : front) queue.erase(std::remove(queue.begin(), queue.end(), w), queue.end());
    queue.insert(queue.begin(), front.begin(), front.end());
    // Vertices that became valid leave Vi.
    queue.erase(std::remove_if(queue.begin(), queue.end(), [&](int w) { return valid(w); }),
                queue.end());
    step.queue = queue;
    r.trace.push_back(std::move(step));
  }
  r.ended = true;
  return r;
}

}  // namespace funsheet::classify
