// The exact solver: the classification as a constraint system solved by Z3 (Sect. 3 step 2,
// and the paper's future work: the best assignment, not the first one found).
#include <z3++.h>

#include <algorithm>

#include "classify/classify.hpp"

namespace funsheet::classify {
namespace {

// The constraint of vertex v: its curves' types form one of its table's patterns.
z3::expr vertex_constraint(z3::context& ctx, const BRep& b, int v, Rules rules,
                           const std::vector<z3::expr>& x) {
  const auto& curves = b.vertices[v].curves;
  z3::expr_vector alts(ctx);
  for (const auto& t : vertex_types(rules, static_cast<int>(curves.size())))
    for (const auto& p : cyclic_variants(t.pattern)) {
      z3::expr_vector eq(ctx);
      for (std::size_t k = 0; k < curves.size(); ++k) eq.push_back(x[curves[k]] == p[k]);
      alts.push_back(z3::mk_and(eq));
    }
  return alts.empty() ? ctx.bool_val(false) : z3::mk_or(alts);
}

}  // namespace

ExactResult solve_exact(const BRep& b, Rules rules, Objective objective, bool all, Domain domain, int max_solutions) {
  ExactResult res;
  z3::context ctx;
  const int nc = static_cast<int>(b.curves.size());
  const int nv = static_cast<int>(b.vertices.size());
  const CurveTypes init = initial_types(b);
  std::vector<z3::expr> x;
  z3::expr_vector domains(ctx);
  for (int c = 0; c < nc; ++c) {
    x.push_back(ctx.int_const(("t" + std::to_string(c)).c_str()));
    z3::expr_vector in(ctx);
    for (int t : curve_domain(b, c, domain)) in.push_back(x[c] == t);
    domains.push_back(z3::mk_or(in));
  }
  std::vector<z3::expr> vc;
  for (int v = 0; v < nv; ++v) vc.push_back(vertex_constraint(ctx, b, v, rules, x));

  // Satisfiability first, with one assumption literal per vertex (for the unsat core).
  {
    z3::solver s(ctx);
    s.add(z3::mk_and(domains));
    z3::expr_vector lits(ctx);
    std::vector<z3::expr> lit;
    for (int v = 0; v < nv; ++v) {
      lit.push_back(ctx.bool_const(("v" + std::to_string(v)).c_str()));
      s.add(z3::implies(lit[v], vc[v]));
      lits.push_back(lit[v]);
    }
    if (s.check(lits) == z3::unsat) {
      // Shrink the core to a minimal one: drop a vertex whenever the rest stays unsat.
      std::vector<int> core;
      z3::expr_vector zc = s.unsat_core();
      for (unsigned i = 0; i < zc.size(); ++i)
        for (int v = 0; v < nv; ++v)
          if (z3::eq(zc[i], lit[v])) core.push_back(v);
      std::sort(core.begin(), core.end());
      for (std::size_t i = 0; i < core.size();) {
        z3::expr_vector rest(ctx);
        for (std::size_t j = 0; j < core.size(); ++j)
          if (j != i) rest.push_back(lit[core[j]]);
        if (s.check(rest) == z3::unsat)
          core.erase(core.begin() + static_cast<long>(i));
        else
          ++i;
      }
      res.conflict = core;
      return res;
    }
  }

  // The objective, as an integer expression.
  z3::expr cost = ctx.int_val(0);
  if (objective != Objective::none) {
    z3::expr_vector terms(ctx);
    for (int c = 0; c < nc; ++c) {
      if (objective == Objective::changes) {
        terms.push_back(z3::ite(x[c] == init[c], ctx.int_val(0), ctx.int_val(1)));
      } else {
        z3::expr e = ctx.int_val(0);
        for (int t : curve_domain(b, c, domain))
          e = z3::ite(x[c] == t, ctx.int_val(static_cast<int64_t>(angle_cost_milli(b, c, t))), e);
        terms.push_back(e);
      }
    }
    if (!terms.empty()) cost = z3::sum(terms);
  }
  auto read = [&](const z3::model& m) {
    CurveTypes t(nc);
    for (int c = 0; c < nc; ++c) t[c] = m.eval(x[c], true).get_numeral_int();
    return t;
  };

  z3::optimize opt(ctx);
  opt.add(z3::mk_and(domains));
  for (int v = 0; v < nv; ++v) opt.add(vc[v]);
  if (objective != Objective::none) opt.minimize(cost);
  if (opt.check() != z3::sat) throw Error(b.source + ": Z3 failed to optimise the classification");
  res.satisfiable = true;
  res.types = read(opt.get_model());
  res.cost = objective_cost(b, res.types, objective);
  const int64_t best = opt.get_model().eval(cost, true).get_numeral_int64();

  if (all) {
    z3::solver s(ctx);
    s.add(z3::mk_and(domains));
    for (int v = 0; v < nv; ++v) s.add(vc[v]);
    s.add(cost == ctx.int_val(best));
    while (s.check() == z3::sat) {
      if (static_cast<int>(res.solutions.size()) == max_solutions) {
        res.truncated = true;
        break;
      }
      CurveTypes t = read(s.get_model());
      z3::expr_vector diff(ctx);
      for (int c = 0; c < nc; ++c) diff.push_back(x[c] != t[c]);
      res.solutions.push_back(std::move(t));
      if (diff.empty()) break;
      s.add(z3::mk_or(diff));
    }
    std::sort(res.solutions.begin(), res.solutions.end());
  }
  return res;
}

}  // namespace funsheet::classify
