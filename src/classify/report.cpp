#include "classify/report.hpp"

#include <sstream>

namespace funsheet::classify {

Objective parse_objective(const std::string& s) {
  if (s == "changes") return Objective::changes;
  if (s == "angles") return Objective::angles;
  if (s == "none") return Objective::none;
  throw Error("unknown objective '" + s + "' (changes, angles or none)");
}
Rules parse_rules(const std::string& s) {
  if (s == "paper") return Rules::paper;
  if (s == "derived") return Rules::derived;
  throw Error("unknown rules '" + s + "' (paper or derived)");
}
Solver parse_solver(const std::string& s) {
  if (s == "greedy") return Solver::greedy;
  if (s == "exact") return Solver::exact;
  throw Error("unknown solver '" + s + "' (greedy or exact)");
}

std::string plan_problem(const Classification& c) {
  if (!c.valid) {
    std::string why = c.options.solver == Solver::greedy ? c.greedy.failure
                      : c.only_unbuildable
                          ? "no buildable assignment: every valid one puts Type 3 on a convex curve, "
                            "whose surfaces do not enter the solid (--domain table lists them)"
                          : "no valid assignment";
    return "classification failed: " + (why.empty() ? std::string("invalid vertices remain") : why);
  }
  const Decomposition& d = c.decomposition;
  if (!d.problems.empty()) return "classification failed: " + d.problems.front();
  for (size_t k = 0; k < d.cuts.size(); ++k)
    if (!d.cuts[k].problem.empty()) return "cut " + std::to_string(k) + ": " + d.cuts[k].problem;
  return "";
}

std::vector<ClassifyOptions> default_chain() {
  ClassifyOptions greedy_paper, exact_paper, exact_derived, greedy_derived;
  exact_paper.solver = Solver::exact;
  exact_derived.solver = Solver::exact;
  exact_derived.rules = Rules::derived;
  greedy_derived.rules = Rules::derived;
  return {greedy_paper, exact_paper, exact_derived, greedy_derived};
}

const char* solver_name(Solver s) { return s == Solver::greedy ? "greedy" : "exact"; }
const char* rules_name(Rules r) { return r == Rules::paper ? "paper" : "derived"; }
std::string chain_name(const ClassifyOptions& o) {
  return std::string(solver_name(o.solver)) + "/" + rules_name(o.rules);
}

nlohmann::json chain_json(const std::vector<ChainAttempt>& attempts) {
  nlohmann::json a = nlohmann::json::array();
  for (const ChainAttempt& t : attempts)
    a.push_back({{"solver", solver_name(t.options.solver)},
                 {"rules", rules_name(t.options.rules)},
                 {"outcome", t.outcome},
                 {"reason", t.reason}});
  return a;
}

Classification classify(const BRep& b, const ClassifyOptions& o, DecompositionMemo* memo) {
  Classification c;
  if (o.solver == Solver::greedy) {
    GreedyResult g = solve_greedy(b, o.rules);
    c = classification_of(b, g.types, o, memo);
    c.valid = c.valid && g.ended;
    c.greedy = std::move(g);
  } else {
    ExactResult e = solve_exact(b, o.rules, o.objective, o.all, o.domain);
    c = classification_of(b, e.satisfiable ? e.types : initial_types(b), o, memo);
    c.valid = c.valid && e.satisfiable;
    if (!e.satisfiable && o.domain == Domain::buildable)
      c.only_unbuildable = solve_exact(b, o.rules, Objective::none, false, Domain::table).satisfiable;
    c.exact = std::move(e);
  }
  if (!c.valid) c.decomposition = {};
  return c;
}

Classification classification_of(const BRep& b, const CurveTypes& types, const ClassifyOptions& o,
                                 DecompositionMemo* memo) {
  auto decomposed = [&](const CurveTypes& t) {
    if (!memo) return decompose(b, t);
    auto it = memo->find(t);
    if (it == memo->end()) it = memo->emplace(t, decompose(b, t)).first;
    return it->second;
  };
  Classification c;
  c.options = o;
  c.initial = initial_types(b);
  c.types = types;
  c.valid = invalid_vertices(b, types, o.rules).empty();
  if (c.valid) {
    c.decomposition = decomposed(c.types);
    // Sect. 3.3 step 4: a virtual curve closing an open cycle that runs along a model curve
    // is that curve; when the cut bisects it, it is split into two hexes by the cycle's level
    // 3 sheets: Type 2 (kept only where its ends stay valid).
    for (int round = 0; round < 4 && !c.decomposition.closure_curves.empty(); ++round) {
      bool changed = false;
      for (int k : c.decomposition.closure_curves) {
        CurveTypes t2 = c.types;
        t2[k] = 2;
        bool ok = true;
        for (int v : b.curves[k].vertices)
          if (v >= 0) ok = ok && vertex_type(b, v, t2, o.rules) != nullptr;
        if (ok) c.types = std::move(t2), changed = true;
      }
      if (!changed) break;
      c.decomposition = decomposed(c.types);
    }
  }
  return c;
}

namespace {
using nlohmann::json;
json pt(const Vec3& p) { return json::array({p.x + 0.0, p.y + 0.0, p.z + 0.0}); }  // no -0
json ends(const BRep& b, int c) {
  const auto& k = b.curves[c];
  if (k.vertices[0] < 0) return json::array({k.points.front(), k.points.front()});
  return json::array({k.points.front(), k.points.back()});
}
const char* objective_name(Objective o) {
  return o == Objective::none ? "none" : o == Objective::changes ? "changes" : "angles";
}
}  // namespace

nlohmann::json report_json(const BRep& b, const Classification& c, bool trace) {
  json j;
  const Rules rules = c.options.rules;
  j["model"] = b.source;
  j["solver"] = c.options.solver == Solver::greedy ? "greedy" : "exact";
  j["rules"] = rules == Rules::paper ? "paper" : "derived";
  json vs = json::array();
  for (std::size_t v = 0; v < b.vertices.size(); ++v) {
    const auto& V = b.vertices[v];
    const VertexType* t = vertex_type(b, static_cast<int>(v), c.types, rules);
    vs.push_back({{"index", V.point},
                  {"point", pt(b.points[V.point])},
                  {"valence", V.curves.size()},
                  {"pattern", vertex_pattern(b, static_cast<int>(v), c.types)},
                  {"type", t ? json(t->name) : json(nullptr)},
                  {"valid", t != nullptr}});
  }
  j["vertices"] = vs;
  json cs = json::array();
  for (std::size_t k = 0; k < b.curves.size(); ++k) {
    const auto& C = b.curves[k];
    cs.push_back({{"id", k},
                  {"ends", ends(b, static_cast<int>(k))},
                  {"type", c.types[k]},
                  {"initial_type", c.initial[k]},
                  {"convex", C.convex},
                  {"dihedral_deg", C.dihedral_deg},
                  {"surfaces", C.surfaces}});
  }
  j["curves"] = cs;
  j["valid"] = c.valid;
  j["changes"] = count_changes(c.types, c.initial);
  if (c.options.solver == Solver::greedy) {
    if (!c.greedy.ended) j["failure"] = c.greedy.failure;
  } else {
    j["objective"] = objective_name(c.options.objective);
    j["domain"] = domain_name(c.options.domain);
    if (c.exact.satisfiable) {
      j["cost"] = c.exact.cost;
    } else {
      json conf = json::array();
      for (int v : c.exact.conflict) conf.push_back(b.vertices[v].point);
      j["conflict"] = conf;
      j["failure"] = c.only_unbuildable ? "no buildable assignment" : "no valid assignment";
    }
    if (c.options.all) {
      j["solutions"] = c.exact.solutions;
      j["solutions_truncated"] = c.exact.truncated;
    }
  }
  const Decomposition& d = c.decomposition;
  json cy = json::array();
  for (const auto& k : d.cycles) {
    json vv = json::array();
    for (int v : k.vertices) vv.push_back(b.vertices[v].point);
    cy.push_back({{"vertices", vv}, {"curves", k.curves}, {"closed", k.closed},
                  {"virtual_curve", k.virtual_curve >= 0 ? json(k.virtual_curve) : json(nullptr)},
                  {"cut", k.cut >= 0 ? json(k.cut) : json(nullptr)}});
  }
  j["cycles"] = cy;
  json vc = json::array();
  for (const auto& v : d.virtual_curves)
    vc.push_back({{"ends", {b.vertices[v.vertices[0]].point, b.vertices[v.vertices[1]].point}},
                  {"kind", v.kind},
                  {"surface", v.surface >= 0 ? json(v.surface) : json(nullptr)},
                  {"cycle", v.cycle}});
  j["virtual_curves"] = vc;
  json cu = json::array();
  for (const auto& k : d.cuts) {
    json polys = json::array();
    for (const auto& p : k.polygons) {
      json q = json::array();
      for (const Vec3& x : p) q.push_back(pt(x));
      polys.push_back(q);
    }
    json o = {{"kind", k.kind}, {"normal", pt(k.normal)}, {"offset", k.offset}, {"polygons", polys}};
    if (k.kind == "cycle") o["cycle"] = k.cycle;
    else if (k.kind == "axial") o["curves"] = k.curves, o["reason"] = k.reason;
    else {
      o["surface"] = k.surface, o["curve"] = k.curve;
      if (!k.curves.empty()) o["curves"] = k.curves;  // an extension of coplanar surfaces: every curve
      if (k.faces_of >= 0) o["faces_of"] = k.faces_of;  // on the faces of that cut, facing the other way
    }
    if (!k.polygon_normals.empty()) {  // a curved surface's ruled extension, a non-planar cycle's spanning surface
      json ns = json::array();
      for (const Vec3& x : k.polygon_normals) ns.push_back(pt(x));
      o[k.kind == "cycle" ? "spanning" : "ruled"] = true;
      o["polygon_normals"] = ns;
    }
    if (!k.problem.empty()) o["problem"] = k.problem;
    cu.push_back(o);
  }
  j["cuts"] = cu;
  json fs = json::array();
  for (const auto& f : d.fun_sheets)
    fs.push_back({{"level", f.level}, {"surfaces", f.surfaces}, {"cuts", f.cuts}, {"side", f.side}});
  j["fun_sheets"] = fs;
  j["problems"] = d.problems;
  if (trace && c.options.solver == Solver::greedy) {
    json tr = json::array();
    json q0 = json::array();
    for (int v : c.greedy.initial_queue) q0.push_back(b.vertices[v].point);
    for (const auto& s : c.greedy.trace) {
      json ch = json::array();
      for (const auto& x : s.changes) ch.push_back({{"ends", ends(b, x.curve)}, {"from", x.from}, {"to", x.to}});
      json q = json::array();
      for (int v : s.queue) q.push_back(b.vertices[v].point);
      tr.push_back({{"vertex", b.vertices[s.vertex].point}, {"before", s.before}, {"changes", ch},
                    {"type", s.type}, {"newly_invalid", s.newly_invalid}, {"invalid_after", q}});
    }
    j["trace"] = tr;
    j["invalid_initially"] = q0;
  }
  return j;
}

std::string trace_text(const BRep& b, const Classification& c) {
  std::ostringstream o;
  auto list = [&](const std::vector<int>& q) {
    std::string s = "{";
    for (std::size_t k = 0; k < q.size(); ++k) s += (k ? ", " : "") + std::to_string(b.vertices[q[k]].point);
    return s + "}";
  };
  o << "Vi = " << list(c.greedy.initial_queue) << "\n";
  int n = 0;
  for (const auto& s : c.greedy.trace) {
    o << ++n << ". fix vertex " << b.vertices[s.vertex].point << " " << pattern_string(s.before) << ":";
    for (const auto& x : s.changes) o << " " << curve_name(b, x.curve) << " " << x.from << "->" << x.to;
    o << " => " << s.type << "; Vi = " << list(s.queue) << "\n";
  }
  if (!c.greedy.ended) o << "stopped: " << c.greedy.failure << "\n";
  return o.str();
}

}  // namespace funsheet::classify
