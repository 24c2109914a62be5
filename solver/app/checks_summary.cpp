//! \file checks_summary.cpp
//! \brief `slamsph checks-summary DIR [options]` (docs/user/commands.md): the check records of a run of the suites
//! (a CTest test that crashed without a record gets a failed one), the tally of comparisons with the preconditions
//! apart, with a baseline the known and unexpected results, the LaTeX tables, the status page and the validation
//! summary. Exit 1 when anything failed (with a baseline: when anything is unexpected).
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "harness/baseline.hpp"
#include "harness/checks.hpp"
#include "harness/latex.hpp"
#include "harness/summary.hpp"
#include "version.hpp"

namespace sph::app {

namespace {

namespace fs = std::filesystem;
using harness::CheckRecord;

struct SummaryOptions {
  std::string dir, tex_dir, ctest_failed, label = "verify", baseline, tier, status, summary_dir;
  bool partial = false;
};

SummaryOptions parse_summary_args(const Args& args) {
  SummaryOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto value = [&](const char* opt) {
      if (i + 1 >= args.size()) throw InputError(std::string(opt) + " needs a value");
      return args[++i];
    };
    if (args[i] == "--tex-dir") o.tex_dir = value("--tex-dir");
    else if (args[i] == "--ctest-failed") o.ctest_failed = value("--ctest-failed");
    else if (args[i] == "--label") o.label = value("--label");
    else if (args[i] == "--baseline") o.baseline = value("--baseline");
    else if (args[i] == "--tier") o.tier = value("--tier");
    else if (args[i] == "--status") o.status = value("--status");
    else if (args[i] == "--summary-dir") o.summary_dir = value("--summary-dir");
    else if (args[i] == "--partial") o.partial = true;
    else if (!args[i].empty() && args[i][0] == '-') throw InputError("unknown option '" + args[i] + "'");
    else if (o.dir.empty()) o.dir = args[i];
    else throw InputError("unexpected argument '" + args[i] + "'");
  }
  if (o.dir.empty()) throw InputError("missing DIR (the check-record directory)");
  if (!o.baseline.empty() && o.tier.empty()) throw InputError("--baseline needs --tier (the baseline's table)");
  return o;
}

//! CTest's LastTestsFailed.log holds lines "N:name".
std::vector<std::string> failed_ctest_tests(const std::string& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon != std::string::npos) out.push_back(line.substr(colon + 1));
  }
  return out;
}

struct Tally {
  int passed = 0, failed = 0;          //!< comparisons
  int pre_passed = 0, pre_failed = 0;  //!< preconditions (a run completed)
  void add(const CheckRecord& r) {
    if (r.precondition) (r.pass ? pre_passed : pre_failed)++;
    else (r.pass ? passed : failed)++;
  }
};

std::string tally_line(const std::string& label, const Tally& t) {
  return label + ": " + std::to_string(t.passed) + " passed, " + std::to_string(t.failed) + " failed";
}

std::string precondition_line(const std::string& label, const Tally& t) {
  return label + ": runs completed: " + std::to_string(t.pre_passed) + " of " + std::to_string(t.pre_passed + t.pre_failed) +
         " (preconditions of the comparisons, not counted in the tally)";
}

std::string known_line(const std::string& label, const harness::BaselineVerdict& v) {
  return label + ": " + std::to_string(v.known) + " known failures, " + std::to_string(v.unexpected.size()) + " unexpected";
}

void write_tex(const std::string& tex_dir, const std::vector<CheckRecord>& records, const Tally& all,
               const std::optional<harness::BaselineVerdict>& verdict) {
  fs::create_directories(tex_dir);
  std::ofstream sum(fs::path(tex_dir) / "summary_counts.tex");
  sum << "\\newcommand{\\checkspassed}{" << all.passed << "}\n\\newcommand{\\checksfailed}{" << all.failed << "}\n"
      << "\\newcommand{\\runscompleted}{" << all.pre_passed << "}\n\\newcommand{\\runsrecorded}{" << all.pre_passed + all.pre_failed
      << "}\n\\newcommand{\\checksknown}{" << (verdict ? std::to_string(verdict->known) : std::string("--")) << "}\n"
      << "\\newcommand{\\checksunexpected}{" << (verdict ? std::to_string(verdict->unexpected.size()) : std::string("--")) << "}\n";
  std::map<std::string, std::vector<CheckRecord>> by_suite;
  for (const auto& r : records) by_suite[r.suite].push_back(r);
  std::ofstream suites(fs::path(tex_dir) / "suite_table.tex");
  suites << "\\begin{tabular}{lrrr}\\hline\n\\textbf{suite} & \\textbf{passed} & \\textbf{failed} & \\textbf{runs completed}\\\\\\hline\n";
  for (const auto& [suite, recs] : by_suite) {
    Tally t;
    for (const auto& r : recs) t.add(r);
    suites << harness::latex_escape(suite) << " & " << t.passed << " & "
           << (t.failed ? "\\textcolor{red}{\\textbf{" + std::to_string(t.failed) + "}}" : std::string("0")) << " & " << t.pre_passed
           << " of " << t.pre_passed + t.pre_failed << "\\\\\n";
    std::ofstream one(fs::path(tex_dir) / ("checks_" + suite + ".tex"));
    one << harness::checks_table(recs, false);
  }
  suites << "\\hline\n\\end{tabular}\n";
  std::vector<CheckRecord> fails;
  for (const auto& r : records)
    if (!r.pass) fails.push_back(r);
  std::ofstream ft(fs::path(tex_dir) / "failed_table.tex");
  if (fails.empty()) ft << "No check failed.\n";
  else ft << harness::checks_table(fails, true);
  std::ofstream ut(fs::path(tex_dir) / "unexpected.tex");
  if (!verdict) ut << "No baseline of expected results was given: every failure above counts.\n";
  else if (verdict->unexpected.empty())
    ut << "Nothing unexpected: every failure above is a known failure of \\texttt{" << harness::latex_escape(verdict->baseline->path)
       << "} (tier " << harness::latex_escape(verdict->baseline->tier) << "), with its reason and the page that explains it.\n";
  else {
    ut << "\\textcolor{red}{\\textbf{Unexpected against \\texttt{" << harness::latex_escape(verdict->baseline->path) << "}:}}\n\\begin{itemize}\n";
    for (const auto& u : verdict->unexpected) ut << "\\item " << harness::latex_escape(u) << "\n";
    ut << "\\end{itemize}\n";
  }
}

//! The validation summary: every comparison with a reference value (table, per-class bias and spread) in TeX,
//! and the data of the predicted-against-reference figure (reports/gnuplot/validation_summary.gp).
void write_comparisons(const SummaryOptions& o, const std::vector<CheckRecord>& records) {
  std::vector<harness::Comparison> cmp;
  for (const auto& r : records)
    if (auto c = harness::as_comparison(r)) cmp.push_back(*c);
  const auto stats = harness::quantity_stats(cmp);
  fs::create_directories(o.summary_dir);
  std::ofstream dat(fs::path(o.summary_dir) / "comparisons.dat");
  dat << "# slamsph " << kVersion << " git " << kGitSha << ": every check with a reference value and tolerance (tier " << o.tier
      << ")\n# class_index reference measured rel_tolerance pass(1/0)   classes:";
  for (std::size_t k = 0; k < stats.size(); ++k) dat << " " << k << "=" << stats[k].quantity;
  dat << "\n";
  for (const auto& c : cmp) {
    std::size_t k = 0;
    while (stats[k].quantity != c.quantity) ++k;
    dat << k << " " << harness::fmt(std::fabs(c.reference), 10) << " " << harness::fmt(std::fabs(c.record.measured), 10) << " "
        << harness::fmt(c.tolerance, 6) << " " << (c.record.pass ? 1 : 0) << "\n";
  }
  std::ofstream names(fs::path(o.summary_dir) / "classes.gp");
  names << "n_classes = " << stats.size() << "\n";
  for (std::size_t k = 0; k < stats.size(); ++k) names << "class_" << k << " = \"" << stats[k].quantity << "\"\n";
  if (o.tex_dir.empty()) return;
  std::ofstream figs(fs::path(o.tex_dir) / "summary_figures.tex");
  for (std::size_t k = 0; k < stats.size(); ++k)
    figs << "\\IfFileExists{" << (fs::absolute(o.summary_dir) / ("summary_" + std::to_string(k) + ".pdf")).string()
         << "}{\\includegraphics[width=0.48\\textwidth]{" << (fs::absolute(o.summary_dir) / ("summary_" + std::to_string(k) + ".pdf")).string()
         << "}}{}\n";
  std::ofstream t(fs::path(o.tex_dir) / "summary_comparisons.tex");
  t << "\\begin{longtable}{p{0.12\\textwidth}p{0.27\\textwidth}rrrrl}\n\\hline\n\\textbf{case} & \\textbf{quantity} & "
       "\\textbf{reference} & \\textbf{measured} & \\textbf{error} & \\textbf{tolerance} & \\textbf{verdict}\\\\\\hline\n\\endhead\n";
  for (const auto& c : cmp)
    t << "\\footnotesize " << harness::latex_escape(c.record.suite) << " & \\footnotesize " << harness::latex_escape(c.record.check)
      << " & " << harness::latex_escape(harness::fmt(c.reference, 4)) << " & " << harness::latex_escape(harness::fmt(c.record.measured, 4))
      << " & " << harness::fmt(100 * c.error, 3) << "\\,\\% & " << harness::fmt(100 * c.tolerance, 3) << "\\,\\% & "
      << (c.record.pass ? "\\textcolor{passgreen}{PASS}" : "\\textcolor{red}{\\textbf{FAIL}}") << "\\\\\n";
  t << "\\hline\n\\end{longtable}\n";
  std::ofstream q(fs::path(o.tex_dir) / "summary_classes.tex");
  q << "\\begin{tabular}{lrrr}\\hline\n\\textbf{class} & \\textbf{comparisons} & \\textbf{bias} & \\textbf{spread}\\\\\\hline\n";
  for (const auto& st : stats)
    q << st.quantity << " & " << st.n << " & " << harness::fmt(100 * st.bias, 3) << "\\,\\% & "
      << (st.n > 1 ? harness::fmt(100 * st.spread, 3) + "\\,\\%" : std::string("--")) << "\\\\\n";
  q << "\\hline\n\\end{tabular}\n";
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

//! Markdown status page: tallies, git sha, date, tier, one row per suite, the failed checks.
void write_status(const SummaryOptions& o, const std::vector<CheckRecord>& records, const Tally& all,
                  const std::optional<harness::BaselineVerdict>& verdict) {
  if (fs::path(o.status).has_parent_path()) fs::create_directories(fs::path(o.status).parent_path());
  std::ofstream s(o.status);
  s << "# `make " << o.label << "`: status\n\n"
    << "Written by `slamsph checks-summary` at the end of `make " << o.label << "`; do not edit.\n\n"
    << "slamsph " << kVersion << ", git " << kGitSha << (kGitDirty ? " (with uncommitted changes)" : "") << ", solver hash " << kSolverHash << ", "
    << utc_now() << (o.tier.empty() ? "" : ", tier " + o.tier) << (o.partial ? ", some suites only" : "") << ".\n\n```\n"
    << tally_line(o.label, all) << "\n";
  if (verdict) s << known_line(o.label, *verdict) << "\n";
  if (all.pre_passed + all.pre_failed > 0) s << precondition_line(o.label, all) << "\n";
  s << "```\n\n| suite | passed | failed | known failures | runs completed |\n|---|---:|---:|---:|---:|\n";
  std::map<std::string, std::vector<CheckRecord>> by_suite;
  for (const auto& r : records) by_suite[r.suite].push_back(r);
  for (const auto& [suite, recs] : by_suite) {
    Tally t;
    int known = 0;
    for (const auto& r : recs) {
      t.add(r);
      known += !r.pass && verdict && verdict->known_of(r) ? 1 : 0;
    }
    s << "| <a id=\"" << suite << "\"></a>`" << suite << "` | " << t.passed << " | " << t.failed << " | "
      << (verdict ? std::to_string(known) : std::string("-")) << " | " << t.pre_passed << " of " << t.pre_passed + t.pre_failed << " |\n";
  }
  if (verdict && !verdict->unexpected.empty()) {
    s << "\n## Unexpected\n\n";
    for (const auto& u : verdict->unexpected) s << "* " << u << "\n";
  }
  s << "\n## Failed checks\n\n";
  bool any = false;
  for (const auto& r : records) {
    if (r.pass) continue;
    any = true;
    const harness::KnownFailure* k = verdict ? verdict->known_of(r) : nullptr;
    s << "* `" << r.suite << "`: " << r.check << ": measured " << harness::fmt(r.measured, 6) << ", expected " << r.expected
      << (k ? " (known: [" + k->page + "](../../" + k->page + "))" : verdict ? " (**unexpected**)" : "") << "\n";
  }
  if (!any) s << "None.\n";
}

}  // namespace

int run_checks_summary(const Args& args) {
  if (!args.empty() && args[0] == "--help") {
    std::cout << "usage: slamsph checks-summary DIR [--tex-dir OUT] [--ctest-failed FILE] [--label NAME]\n"
                 "         [--baseline FILE --tier TIER [--partial]] [--status FILE.md] [--summary-dir DIR]\n";
    return 0;
  }
  const SummaryOptions o = parse_summary_args(args);
  std::vector<CheckRecord> records = harness::read_records(o.dir);
  std::set<std::string> suites_with_failure;
  for (const auto& r : records)
    if (!r.pass) suites_with_failure.insert(r.suite);
  if (!o.ctest_failed.empty())
    for (const auto& test : failed_ctest_tests(o.ctest_failed))
      if (!suites_with_failure.count(test))
        records.push_back({test, "test ran to completion", 0.0, "exit status 0", false,
                           "the CTest test failed without a failing check record (crash, abort or Boost.Test "
                           "assertion outside a record); see its log in build/Testing/Temporary/LastTest.log"});
  Tally all;
  for (const auto& r : records) all.add(r);
  std::optional<harness::Baseline> baseline;
  std::optional<harness::BaselineVerdict> verdict;
  if (!o.baseline.empty()) {
    baseline = harness::read_baseline(o.baseline, o.tier);
    verdict = harness::compare_with_baseline(records, *baseline, o.partial);
  }
  if (!o.tex_dir.empty()) write_tex(o.tex_dir, records, all, verdict);
  if (!o.status.empty()) write_status(o, records, all, verdict);
  if (!o.summary_dir.empty()) write_comparisons(o, records);

  for (const auto& r : records)
    if (!r.pass) {
      const harness::KnownFailure* k = verdict ? verdict->known_of(r) : nullptr;
      std::cout << "FAIL " << r.suite << ": " << r.check << ": measured " << harness::fmt(r.measured, 10) << ", expected "
                << r.expected << (k ? " [known: " + k->page + "]" : "") << "\n";
    }
  if (all.pre_passed + all.pre_failed > 0) std::cout << precondition_line(o.label, all) << "\n";
  std::cout << tally_line(o.label, all) << "\n";
  if (verdict) {
    std::cout << known_line(o.label, *verdict) << "\n";
    for (const auto& u : verdict->unexpected) std::cout << o.label << ": unexpected: " << u << "\n";
    return verdict->unexpected.empty() && !records.empty() ? 0 : 1;
  }
  return all.failed == 0 && all.pre_failed == 0 && all.passed > 0 ? 0 : 1;
}

}  // namespace sph::app
