//! \file panel_choices.cpp
//! \brief `slamsph panel-study DIR --choices [--collect]`: how far the choices the specification leaves open (method.md
//! [U], docs/method/choices.md; study.toml [choices]) move an insulation-panel study: one point at one tier as the case
//! file has it and once per [[choices.variant]] (OUT/<point>_<tier>_<variant>), measured by measure_panel_point into
//! OUT/choices/. Checks: every run completed; per variant and measure (times excepted) |q_variant - q_case| / |q_case|
//! <= choices.moved_rel (a measure an open choice moves more is not determined by the paper's description of the method).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/panel_study.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"
#include "run/runner.hpp"
#include "harness/checks.hpp"
#include "harness/latex.hpp"
#include "run/case_spec.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;
constexpr double kNaN = PointResult::kNaN;

std::string cell(double v) { return std::isfinite(v) ? harness::fmt(v, 3) : std::string("--"); }

//! "+430" / "-3.4" / "+0.0" (per cent, signed; one decimal below 10 %), "--" when undetermined.
std::string signed_percent(double rel) {
  if (!std::isfinite(rel)) return "--";
  char b[32];
  std::snprintf(b, sizeof b, std::fabs(100 * rel) < 10 ? "%+.1f" : "%+.0f", 100 * rel);
  return b;
}
}  // namespace

void read_panel_choices(const toml::table& ct, PanelStudy& s) {
  io::TableReader r(ct, "choices");
  PanelChoices& C = s.choices;
  C.point = r.string("point", std::nullopt);
  C.tier = r.string("tier", std::nullopt);
  C.moved_rel = r.real("moved_rel", std::nullopt, 0.0, 1.0, true);
  C.why = r.string("why", std::nullopt);
  for (const toml::table* v : r.tables("variant")) {
    io::TableReader vr(*v, "choices.variant[" + std::to_string(C.variants.size()) + "]");
    PanelVariant pv;
    pv.name = vr.string("name", std::nullopt);
    pv.set = vr.strings("set", {}, {});
    pv.why = vr.string("why", std::nullopt);
    vr.finish();
    if (pv.name.empty() || pv.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      throw InputError("study.toml: choices.variant.name = \"" + pv.name + "\" is not allowed (lower-case letters, digits and _: it names a folder)");
    for (const auto& q : C.variants)
      if (q.name == pv.name) throw InputError("study.toml: choices.variant.name = \"" + pv.name + "\" is used twice");
    if (pv.set.empty()) throw InputError("study.toml: choices.variant \"" + pv.name + "\" has an empty set (it must change a setting)");
    C.variants.push_back(pv);
  }
  r.finish();
  if (C.variants.empty()) throw InputError("study.toml: [choices] has no [[choices.variant]]");
  bool found = false;
  for (const auto& q : s.points) found = found || q.name == C.point;
  if (!found) throw InputError("study.toml: choices.point = \"" + C.point + "\" is not a [[point]] name");
  if (!s.toml["tiers"][C.tier].is_table()) {
    std::string names;
    for (const auto& [k, v] : *s.toml["tiers"].as_table()) names += (names.empty() ? "" : ", ") + std::string(k.str());
    throw InputError("study.toml: choices.tier = \"" + C.tier + "\" is not a tier of the study (one of: " + names + ")");
  }
  s.has_choices = true;
}

PanelStudy variant_study(const PanelStudy& s, const PanelVariant& v) {
  const PanelStudy t = s.tier == s.choices.tier ? s : read_panel_study(s.dir, s.choices.tier);
  PanelStudy r = t;
  r.tier = s.choices.tier + "_" + v.name;
  r.tier_why = v.why;
  r.points.clear();
  for (const auto& q : s.points)
    if (q.name == s.choices.point) {
      PanelPoint p = q;
      p.set.insert(p.set.end(), v.set.begin(), v.set.end());
      r.points.push_back(p);
    }
  r.base_point = s.choices.point;
  // a variant that changes nothing (a setting equal to the case file's) would report a change of zero as a finding
  const PanelPoint* tp = nullptr;
  for (const auto& q : t.points)
    if (q.name == s.choices.point) tp = &q;
  const auto resolved = [&](const PanelStudy& st, const PanelPoint& p) { return run::resolved_text(run::load_case(st.case_file, st.overrides(p))); };
  std::string mine;
  try {
    mine = resolved(r, r.points.front());
  } catch (const InputError& e) {
    throw InputError("study.toml: choices.variant \"" + v.name + "\": " + e.what());
  }
  if (resolved(t, *tp) == mine) {
    std::string set;
    for (const auto& a : v.set) set += (set.empty() ? "" : ", ") + a;
    throw InputError("study.toml: choices.variant \"" + v.name + "\" (set = " + set +
                     ") changes nothing: the case file already has these settings at tier " + s.choices.tier);
  }
  return r;
}

int collect_panel_choices(const PanelStudy& s, const std::string& out) {
  const PanelChoices& C = s.choices;
  const fs::path cdir = fs::path(out) / "choices";
  fs::create_directories(cdir);
  const run::CaseSpec base = run::load_case(s.case_file, {});
  harness::CheckLog log(base.id + "_choices");
  std::ofstream peaks(cdir / "peaks.dat");
  write_peaks_header(peaks, s, base.id + " open choices, point " + C.point + ", tier " + C.tier + " (run case: the case file's choices; else the variant)", "run");

  // the case file's choices: the tier's own run of the point
  const PanelStudy t = s.tier == C.tier ? s : read_panel_study(s.dir, C.tier);
  const PanelPoint* tp = nullptr;
  for (const auto& q : t.points)
    if (q.name == C.point) tp = &q;
  std::vector<std::string> tags{"case"};
  std::vector<std::string> settings{"as the case file"};
  std::vector<PointResult> res;
  std::vector<fs::path> dirs{t.run_dir(out, *tp)};
  res.push_back(measure_panel_point(t, *tp, dirs.back(), cdir, "case", peaks, false));
  for (const auto& v : C.variants) {
    const PanelStudy r = variant_study(s, v);
    dirs.push_back(r.run_dir(out, r.points.front()));
    res.push_back(measure_panel_point(r, r.points.front(), dirs.back(), cdir, v.name, peaks, false));
    tags.push_back(v.name);
    std::string set;
    for (const auto& a : v.set) set += (set.empty() ? "" : ", ") + a;
    settings.push_back(set);
  }
  for (std::size_t k = 0; k < res.size(); ++k)
    log.precondition((k ? tags[k] : C.point + " at tier " + C.tier) + ": run completed", res[k].ok,
              std::string(k ? "each variant is compared with the case file's run of the point" : "every variant is compared with it") +
                  " (run.json in " + dirs[k].string() + ": " + (res[k].status.empty() ? std::string("none") : res[k].status) +
                  "; slamsph panel-study --choices" + (k ? " or --choice " + tags[k] : std::string()) + ")");

  std::vector<PanelMeasure> ms = panel_measures(s);
  ms.push_back({"v_contact", "panel speed at first contact", "$v_c$ [m/s]", "m/s", 1.0, [](const PointResult& r) { return r.ok ? r.v_contact : kNaN; }});
  const std::size_t nv = res.size();
  std::vector<std::vector<double>> change(nv, std::vector<double>(ms.size(), kNaN));
  for (std::size_t k = 1; k < nv; ++k)
    for (std::size_t m = 0; m < ms.size(); ++m) {
      const double q0 = ms[m].get(res[0]), q = ms[m].get(res[k]);
      change[k][m] = (q - q0) / std::fabs(q0);
      if (ms[m].unit == "s") continue;  // a time is shown, not checked: a relative change of a clock reading means nothing
      log.at_most(tags[k] + ": " + ms[m].label + ": |q(variant) - q(case)| / |q(case)|", std::fabs(change[k][m]), C.moved_rel,
                  "variant " + tags[k] + " (" + settings[k] + "): " + C.variants[k - 1].why + ". A measure that an open choice moves by more than " +
                      harness::fmt(100 * C.moved_rel, 3) + " % (study.toml choices.moved_rel) is not determined by the paper's description of the method: " + C.why);
    }

  std::ofstream dat(cdir / "choices.dat");
  dat << "# slamsph panel-study " << base.id << " open choices: point " << C.point << " at tier " << C.tier << ", git " << kGitSha
      << "\n# rows: case = the case file's choices, then each variant (study.toml [[choices.variant]]); columns:";
  for (const auto& m : ms) dat << " " << m.col << " = " << m.label << ";";
  dat << " nan: not run\n# run t_contact[s] t_left_corner[s]";
  for (const auto& m : ms) dat << " " << m.col << "[" << m.unit << "]";
  dat << "\n";
  for (std::size_t k = 0; k < nv; ++k) {
    dat << tags[k] << " " << res[k].t_contact << " " << res[k].t_left_corner;
    for (const auto& m : ms) dat << " " << m.get(res[k]);
    dat << "\n";
  }

  // one row per measure, one column per run (the variants' names head the columns)
  std::ofstream tex(cdir / "choices.tex");
  tex << "\\begin{tabular}{l";
  for (std::size_t k = 0; k < nv; ++k) tex << "r";
  tex << "}\\toprule";
  for (std::size_t k = 0; k < nv; ++k) tex << " & \\texttt{" << harness::latex_escape(tags[k]) << "}";
  tex << "\\\\\\midrule\n";
  for (std::size_t m = 0; m < ms.size(); ++m) {
    tex << ms[m].tex;
    for (std::size_t k = 0; k < nv; ++k) {
      tex << " & " << cell(ms[m].scale * ms[m].get(res[k]));
      if (k > 0 && ms[m].unit != "s") tex << " (" << signed_percent(change[k][m]) << ")";
    }
    tex << "\\\\\n";
  }
  tex << "\\bottomrule\\end{tabular}\n";

  std::ofstream info(cdir / "choices_info.tex");
  info << "Point \\texttt{" << harness::latex_escape(C.point) << "} at tier \\texttt{" << harness::latex_escape(C.tier)
       << "}, run as the case file has it (row \\texttt{case}) and once with each variant's settings (in brackets: the change against "
          "\\texttt{case}, per cent; checked against " << harness::fmt(100 * C.moved_rel, 3) << "~\\%, times excepted). "
       << harness::latex_escape(C.why) << "\n\\begin{itemize}\n";
  for (std::size_t k = 1; k < nv; ++k)
    info << "\\item \\texttt{" << harness::latex_escape(tags[k]) << "}: \\texttt{" << harness::latex_escape(settings[k]) << "}. "
         << harness::latex_escape(C.variants[k - 1].why) << "\n";
  info << "\\end{itemize}\n";
  std::vector<std::string> gaps;
  for (std::size_t k = 0; k < nv; ++k)
    if (res[k].ok)
      for (const auto& pn : s.probes)
        if (res[k].gap.at(pn) > 0) gaps.push_back(harness::latex_escape(tags[k]) + " " + pn + " " + harness::fmt(1e3 * res[k].gap.at(pn), 3) + "~ms");
  info << gap_note(gaps) << "\n";

  std::size_t n_ok = 0;
  for (const auto& r : res) n_ok += r.ok ? 1 : 0;
  std::cout << "panel-study " << base.id << " choices: " << n_ok << " of " << nv
            << " runs measured (the others not run to completion with the current configuration)\n";
  std::cout << "panel-study " << base.id << " choices: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
  return log.failures() > 0 ? 1 : 0;
}

}  // namespace sph::app
