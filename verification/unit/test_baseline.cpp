//! \file test_baseline.cpp
//! \brief The expected-results baseline (harness/baseline.hpp) and the validation summary's comparisons
//! (harness/summary.hpp): a listed failure is known, an unlisted one, a listed pass, a wrong record count and a
//! listed suite not run are unexpected; "X (rel t)" and "X +- t" are comparisons, bounds and preconditions are not.
#define BOOST_TEST_MODULE baseline
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "harness/baseline.hpp"
#include "harness/summary.hpp"
#include "unit/test_support.hpp"

using sph::test::log;
using namespace sph::harness;
namespace fs = std::filesystem;

namespace {

CheckRecord rec(const std::string& suite, const std::string& check, bool pass, double measured = 1,
                const std::string& expected = "true", bool precondition = false) {
  CheckRecord r{suite, check, measured, expected, pass, "test"};
  r.precondition = precondition;
  return r;
}

Baseline baseline() {
  const fs::path dir = fs::temp_directory_path() / "slamsph_test_baseline";
  fs::create_directories(dir / "validation");
  std::ofstream(dir / "page.md") << "# page\n";
  std::ofstream(dir / "validation" / "expected.toml")
      << "[default.records]\na = 3\nb = 1\n\n[[default.known_failure]]\nsuite = \"a\"\ncheck = \"peak\"\n"
         "reason = \"unresolved\"\npage = \"page.md#findings\"\n";
  return read_baseline((dir / "validation" / "expected.toml").string(), "default");
}

}  // namespace

BOOST_AUTO_TEST_CASE(known_and_unexpected) {
  const Baseline b = baseline();
  const std::vector<CheckRecord> as_listed = {rec("a", "run completed", true, 1, "true", true),
                                              rec("a", "peak (0.1 0.2 MPa)", false), rec("a", "time", true),
                                              rec("b", "front", true)};
  const auto v = compare_with_baseline(as_listed, b, false);
  SPH_CHECK(log().near("as listed: known failures", v.known, 1, 0, "the listed check, named with its measured values"));
  SPH_CHECK(log().near("as listed: unexpected", static_cast<double>(v.unexpected.size()), 0, 0, "the results are the baseline's"));
  auto fixed = as_listed;
  fixed[1].pass = true;
  SPH_CHECK(log().near("a listed failure that passes: unexpected", static_cast<double>(compare_with_baseline(fixed, b, false).unexpected.size()), 1, 0,
                       "fixed: the baseline must be updated"));
  auto regressed = as_listed;
  regressed[2].pass = false;
  SPH_CHECK(log().near("an unlisted failure: unexpected", static_cast<double>(compare_with_baseline(regressed, b, false).unexpected.size()), 1, 0,
                       "a regression"));
  auto dropped = as_listed;
  dropped.erase(dropped.begin() + 2);
  SPH_CHECK(log().near("a record missing: unexpected", static_cast<double>(compare_with_baseline(dropped, b, false).unexpected.size()), 1, 0,
                       "a check that no longer runs must not pass silently"));
  const std::vector<CheckRecord> only_a(as_listed.begin(), as_listed.begin() + 3);
  SPH_CHECK(log().near("a listed suite not run: unexpected", static_cast<double>(compare_with_baseline(only_a, b, false).unexpected.size()), 1, 0,
                       "a case that did not run"));
  SPH_CHECK(log().near("... unless only some suites ran (--partial)", static_cast<double>(compare_with_baseline(only_a, b, true).unexpected.size()), 0, 0,
                       "make validate CASES=..."));
}

BOOST_AUTO_TEST_CASE(bad_baseline_is_refused) {
  bool refused = false;
  try {
    read_baseline(baseline().path, "paper");
  } catch (const sph::InputError&) {
    refused = true;
  }
  SPH_CHECK(log().holds("a tier the baseline lacks is refused", refused, "exit 2 naming the table"));
}

BOOST_AUTO_TEST_CASE(comparisons) {
  const auto rel = as_comparison(rec("c", "first-impact peak P", false, 4.0, "2.0 (rel 0.5)"));
  const auto abs = as_comparison(rec("c", "time of the peak T", true, 2.5, "2.45 +- 0.15"));
  SPH_CHECK(log().holds("'X (rel t)' is a comparison", rel.has_value(), "reference value and relative tolerance"));
  SPH_CHECK(log().holds("'X +- t' is a comparison", abs.has_value(), "reference value and absolute tolerance"));
  if (rel && abs) {
    SPH_CHECK(log().near("its relative error", rel->error, 1.0, 1e-12, "(4 - 2) / 2"));
    SPH_CHECK(log().near("an absolute tolerance as relative", abs->tolerance, 0.15 / 2.45, 1e-12, "0.15 / 2.45"));
    SPH_CHECK(log().holds("classes by the name's words", rel->quantity == "peak pressures" && abs->quantity == "times",
                          "peak -> peak pressures, time -> times"));
  }
  SPH_CHECK(log().holds("a bound is not a comparison", !as_comparison(rec("c", "speed", true, 120, ">= 100")), "no reference value"));
  SPH_CHECK(log().holds("a precondition is not a comparison", !as_comparison(rec("c", "run", true, 1, "1 (rel 0.1)", true)),
                        "that a run completed compares with nothing"));
  if (rel) {
    const auto s = quantity_stats({*rel, *rel});
    SPH_CHECK(log().near("bias of two equal errors", s.at(0).bias, 1.0, 1e-12, "their mean"));
    SPH_CHECK(log().near("spread of two equal errors", s.at(0).spread, 0.0, 1e-12, "zero"));
  }
}
