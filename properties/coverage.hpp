#pragma once
// Runs a rapidcheck property as a GoogleTest and checks that its cases reached what the
// property names (issue 11). Every case tags itself (RC_TAG, "dimension: kind", e.g.
// "surface: patch", "refusal: self_touching"); after a passing run this prints
//   [ coverage ] Suite.Name: N cases, D discards (x % of tries)
//   [ coverage ]   <tag>  <cases> (<share> %)              one line per tag, sorted
//   [ coverage ]   need <tags> >= <min> %: <share> %       one line per stated minimum
// besides rapidcheck's own distribution, and fails the test when the discards exceed their
// bound (10 % of the tries by default) or a stated minimum share is not reached. Minimums
// are set well below the generators' expected shares, so that a passing generator does not
// fail by chance at the default 100 cases (each is more than 4 standard deviations off).
//
// The case count is rapidcheck's (100, RC_PARAMS="max_success=N" overrides it) unless a
// property states its own default (expensive properties: each case runs the whole pipeline).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace funsheet::test {

/// Cases tagged with any of `tags` must be at least `share` (0..1) of the passing cases.
struct MinShare {
  std::vector<std::string> tags;
  double share;
};

using Shares = std::vector<MinShare>;

/// Two lists of minimums as one.
inline std::vector<MinShare> operator+(std::vector<MinShare> a, const std::vector<MinShare>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct PropertySpec {
  std::vector<MinShare> min_shares = {};
  int default_cases = 0;           // 0: rapidcheck's default (100)
  double max_discard_share = 0.10;  // of the tries (passing + discarded cases)
};

namespace detail {
/// A tag as the property wrote it (rapidcheck stores strings shown, in quotes).
inline std::string unquoted(const std::string& t) {
  return t.size() >= 2 && t.front() == '"' && t.back() == '"' ? t.substr(1, t.size() - 2) : t;
}
inline std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}
inline std::string percent(double x) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << 100 * x;
  return o.str();
}
}  // namespace detail

/// What a passing run covered.
struct Coverage {
  int cases = 0, discards = 0;
  std::map<std::string, int> tag_cases;  // tag -> number of cases carrying it
  double share(const std::vector<std::string>& tags, const rc::detail::Distribution& d) const {
    int n = 0;
    for (const auto& [case_tags, count] : d) {
      bool any = false;
      for (const std::string& t : tags)
        for (const std::string& c : case_tags) any = any || detail::unquoted(c) == t;
      n += any ? count : 0;
    }
    return cases == 0 ? 0.0 : static_cast<double>(n) / cases;
  }
};


/// Checks `body` (a property without arguments: it draws with *gen) in the current
/// GoogleTest, then reports and checks its coverage as described above.
template <class Body>
Coverage check_covered(Body body, const PropertySpec& spec = {}) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  rc::detail::TestMetadata md;
  md.id = std::string(info->test_suite_name()) + "/" + info->name();
  md.description = info->name();
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  const char* env = std::getenv("RC_PARAMS");
  if (spec.default_cases > 0 && !(env && std::strstr(env, "max_success"))) params.maxSuccess = spec.default_cases;
  // Count tries and discards (RC_PRE / RC_DISCARD throw a Discard result, a generator that
  // cannot generate throws GenerationFailure; rapidcheck counts both as discards).
  int tries = 0, discards = 0;
  auto counted = [&] {
    ++tries;
    try {
      body();
    } catch (const rc::detail::CaseResult& r) {
      if (r.type == rc::detail::CaseResult::Type::Discard) ++discards;
      throw;
    } catch (const rc::GenerationFailure&) {
      ++discards;
      throw;
    }
  };
  const auto result = rc::detail::checkTestable(counted, md, params);
  Coverage c;
  if (!result.template is<rc::detail::SuccessResult>()) {
    std::ostringstream s;
    rc::detail::printResultMessage(result, s);
    ADD_FAILURE() << s.str();
    return c;
  }
  const auto& success = result.template get<rc::detail::SuccessResult>();
  rc::detail::printResultMessage(result, std::cout);  // rapidcheck's own distribution
  std::cout << "\n";
  c.cases = success.numSuccess;
  c.discards = discards;
  for (const auto& [case_tags, count] : success.distribution)
  {
    std::set<std::string> tags;
    for (const std::string& t : case_tags) tags.insert(detail::unquoted(t));
    for (const std::string& t : tags) c.tag_cases[t] += count;
  }
  const int all = c.cases + c.discards;
  const double discard_share = all ? static_cast<double>(c.discards) / all : 0.0;
  std::cout << "[ coverage ] " << name << ": " << c.cases << " cases, " << c.discards << " discards ("
            << detail::percent(discard_share) << " % of tries)\n";
  for (const auto& [t, n] : c.tag_cases)
    std::cout << "[ coverage ]   " << std::left << std::setw(48) << t << std::right << std::setw(6) << n << " ("
              << detail::percent(static_cast<double>(n) / c.cases) << " %)\n";
  for (const MinShare& m : spec.min_shares) {
    const double got = c.share(m.tags, success.distribution);
    const bool ok = got >= m.share;
    std::cout << "[ coverage ]   need " << detail::join(m.tags, " | ") << " >= " << detail::percent(m.share)
              << " %: " << detail::percent(got) << " %" << (ok ? "" : "  FAILED") << "\n";
    EXPECT_TRUE(ok) << name << ": cases tagged " << detail::join(m.tags, " | ") << " are " << detail::percent(got)
                    << " % of " << c.cases << ", below the stated " << detail::percent(m.share) << " %";
  }
  EXPECT_LE(discard_share, spec.max_discard_share)
      << name << ": " << c.discards << " discards for " << c.cases << " passing cases";
  std::cout.flush();
  return c;
}

}  // namespace funsheet::test

/// A property as a GoogleTest whose coverage is checked (check_covered): the body follows,
///   FUNSHEET_PROP(Suite, Name, {{{"surface: patch", "surface: hexset-in"}, 0.3}}) { ... }
/// the third argument is a PropertySpec (braced, or a named one; {} for the defaults).
#define FUNSHEET_PROP(Suite, Name, ...)                                                  \
  static void funsheetProp_##Suite##_##Name();                                           \
  TEST(Suite, Name) {                                                                    \
    ::funsheet::test::check_covered(&funsheetProp_##Suite##_##Name,                      \
                                    ::funsheet::test::PropertySpec(__VA_ARGS__));        \
  }                                                                                      \
  static void funsheetProp_##Suite##_##Name()
