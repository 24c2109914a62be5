//! \file panel_ladder.cpp
//! \brief `slamsph panel-study DIR --ladder [--collect]`: the resolution ladder of an insulation-panel study (study.toml
//! [ladder]): one point at each spacing of ladder.dx from one start (ladder.start_gap), measured by measure_panel_point,
//! tabulated in OUT/ladder/ with the observed order and GCI of the three finest rungs (harness::richardson). Checks: per
//! measure, the two finest rungs within ladder.settled_rel; with ladder.start_tier, that tier's run of the point (the
//! finest spacing, its own start) beside them, each measure's change with the start alone within ladder.settled_rel.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

#include "app/panel_study.hpp"
#include "harness/checks.hpp"
#include "harness/convergence.hpp"
#include "harness/latex.hpp"
#include "run/case_spec.hpp"
#include "run/runner.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;
constexpr double kNaN = PointResult::kNaN;

}  // namespace

std::vector<PanelMeasure> panel_measures(const PanelStudy& s) {
  const std::string first = s.probes.front();
  std::vector<PanelMeasure> ms;
  for (const auto& n : s.probes)
    ms.push_back({n + "_peak", n + " peak", n + " [MPa]", "Pa", 1e-6, [n](const PointResult& r) { return r.ok ? r.pulse.at(n).peak : kNaN; }});
  ms.push_back({first + "_box", first + " peak of the " + harness::fmt(1e3 * s.noise_width, 2) + " ms box average", first + " box [MPa]", "Pa", 1e-6,
                [first](const PointResult& r) { return r.ok ? r.peak_box.at(first) : kNaN; }});
  // the impulse from 1 ms before contact to the end of the run (the pulse window of the collect): the load a stiff
  // structure feels from a spike much shorter than its natural period, and less bound to the spacing than the peak
  ms.push_back({first + "_impulse", first + " impulse from " + harness::fmt(1e3 * PointResult::kPulseLead, 3) + " ms before contact to the end", first + " impulse [Pa\\,s]", "Pa*s", 1.0,
                [first](const PointResult& r) { return r.ok ? r.pulse.at(first).impulse : kNaN; }});
  ms.push_back({"air_area", "largest trapped air area", "air area [cm$^2$]", "m^2", 1e4, [](const PointResult& r) { return r.ok ? r.V_max : kNaN; }});
  ms.push_back({"air_p", "largest mean trapped-air pressure", "air $p$ [kPa]", "Pa", 1e-3, [](const PointResult& r) { return r.ok ? r.p_bubble_max : kNaN; }});
  ms.push_back({"t_" + first + "_peak", "time of the " + first + " peak", first + " at [ms]", "s", 1e3, [first](const PointResult& r) { return r.ok ? r.pulse.at(first).x_peak : kNaN; }});
  return ms;
}

int collect_panel_ladder(const PanelStudy& s, const std::string& out) {
  const PanelLadder& L = s.ladder;
  const fs::path ldir = fs::path(out) / "ladder";
  fs::create_directories(ldir);
  const run::CaseSpec base = run::load_case(s.case_file, {});
  harness::CheckLog log(base.id + "_ladder");
  std::ofstream peaks(ldir / "peaks.dat");
  write_peaks_header(peaks, s, base.id + " resolution ladder, point " + L.point + ", start " + harness::fmt(L.start_gap, 6) + " m", "rung");
  // ladder.start_tier: that tier's run of the point, at the finest rung's spacing and its own start
  const bool by_start = !L.start_tier.empty();
  PointResult rs_start;
  double start_gap_other = kNaN;
  if (by_start) {
    const PanelStudy ts = read_panel_study(s.dir, L.start_tier);
    const PanelPoint* tp = nullptr;
    for (const auto& q : ts.points)
      if (q.name == L.point) tp = &q;
    // (read_panel_study checked that this tier runs the point at the finest rung's spacing)
    start_gap_other = ts.start_gap;
    const fs::path dir = ts.run_dir(out, *tp);
    rs_start = measure_panel_point(ts, *tp, dir, ldir, "start_" + L.start_tier, peaks, false);
    log.precondition(L.start_tier + " tier (start " + harness::fmt(1e3 * ts.start_gap, 4) + " mm): run completed", rs_start.ok,
              "the " + L.start_tier + " tier's run of " + L.point + " is compared with the finest rung (run.json in " + dir.string() + ": " +
                  (rs_start.status.empty() ? std::string("none") : rs_start.status) + "; slamsph panel-study --tier " + L.start_tier +
                  " --point " + L.point + ")");
  }

  std::vector<double> dx;
  std::vector<PointResult> res;
  for (double d : L.dx) {
    const PanelStudy rs = rung_study(s, d);
    const PanelPoint& p = rs.points.front();
    const fs::path dir = rs.run_dir(out, p);
    PointResult r = measure_panel_point(rs, p, dir, ldir, rs.tier, peaks, false);
    log.precondition(rs.tier + ": run completed", r.ok,
              "every rung of the ladder must have run to completion with the current configuration (run.json in " + dir.string() + ": " +
                  (r.status.empty() ? std::string("none") : r.status) + "; slamsph panel-study --rung " + harness::fmt(d, 6) + ")");
    dx.push_back(d);
    res.push_back(r);
  }

  const std::vector<PanelMeasure> ms = panel_measures(s);

  const std::size_t n = dx.size();
  std::vector<double> change(ms.size(), kNaN);
  std::vector<harness::Richardson> rich;
  for (std::size_t m = 0; m < ms.size(); ++m) {
    const double qf = ms[m].get(res[n - 1]), q2 = ms[m].get(res[n - 2]);
    std::vector<double> q;
    for (const auto& r : res) q.push_back(ms[m].get(r));
    rich.push_back(harness::richardson(dx, q));
    if (ms[m].unit == "s") continue;  // a time is shown, not checked: a relative change of a clock reading means nothing
    change[m] = std::fabs(qf - q2) / std::fabs(qf);
    log.at_most(ms[m].label + ": |q(" + harness::fmt(1e3 * dx[n - 1], 3) + " mm) - q(" + harness::fmt(1e3 * dx[n - 2], 3) + " mm)| / q(" +
                    harness::fmt(1e3 * dx[n - 1], 3) + " mm)",
                change[m], L.settled_rel,
                "a measure has settled on the ladder when its two finest rungs differ by at most " + harness::fmt(100 * L.settled_rel, 3) +
                    " % (study.toml ladder.settled_rel): " + L.why);
  }

  // the start alone: the same point, spacing and numerics from the ladder's start and the start tier's
  std::vector<double> change_start(ms.size(), kNaN);
  if (by_start)
    for (std::size_t m = 0; m < ms.size(); ++m) {
      if (ms[m].unit == "s") continue;
      const double qo = ms[m].get(rs_start), qf = ms[m].get(res[n - 1]);
      change_start[m] = std::fabs(qf - qo) / std::fabs(qo);
      log.at_most(ms[m].label + ": |q(start " + harness::fmt(1e3 * L.start_gap, 4) + " mm) - q(start " + harness::fmt(1e3 * start_gap_other, 4) +
                      " mm)| / q(start " + harness::fmt(1e3 * start_gap_other, 4) + " mm) at " + harness::fmt(1e3 * dx[n - 1], 3) + " mm",
                  change_start[m], L.settled_rel,
                  "the same point, spacing and numerics started " + harness::fmt(1e3 * L.start_gap, 4) + " and " + harness::fmt(1e3 * start_gap_other, 4) +
                      " mm above the water (ladder.start_gap, tiers." + L.start_tier +
                      ".start_gap), each at the speed of the gravity-only fall from the paper's start: a measure of the impact that moves "
                      "with the start by more than a settled measure moves between the two finest rungs (ladder.settled_rel) is not "
                      "determined by one run");
    }

  std::ofstream dat(ldir / "ladder.dat");
  dat << "# slamsph panel-study " << base.id << " resolution ladder: point " << L.point << " at each spacing, start " << L.start_gap
      << " m above the water, git " << kGitSha << "\n# columns after the events (paper clock):";
  for (const auto& m : ms) dat << " " << m.col << " = " << m.label << ";";
  dat << " nan: rung not run\n# dx[m] t_contact[s] t_left_corner[s]";
  for (const auto& m : ms) dat << " " << m.col << "[" << m.unit << "]";
  dat << "\n";
  for (std::size_t k = 0; k < n; ++k) {
    dat << dx[k] << " " << res[k].t_contact << " " << res[k].t_left_corner;
    for (const auto& m : ms) dat << " " << m.get(res[k]);
    dat << "\n";
  }
  fs::remove(ldir / "ladder_start.dat");
  if (by_start) {  // the start tier's row, in ladder.dat's columns
    std::ofstream sd(ldir / "ladder_start.dat");
    sd << "# slamsph panel-study " << base.id << " resolution ladder: point " << L.point << " at the finest rung's spacing from the " << L.start_tier
       << " tier's start, " << start_gap_other << " m above the water (ladder.start_tier), git " << kGitSha
       << "\n# columns as in ladder.dat; nan: not run\n# dx[m] t_contact[s] t_left_corner[s]";
    for (const auto& m : ms) sd << " " << m.col << "[" << m.unit << "]";
    sd << "\n" << dx[n - 1] << " " << rs_start.t_contact << " " << rs_start.t_left_corner;
    for (const auto& m : ms) sd << " " << m.get(rs_start);
    sd << "\n";
  }
  std::ofstream tex(ldir / "ladder.tex");
  tex << "\\begin{tabular}{r";
  for (std::size_t m = 0; m < ms.size(); ++m) tex << "r";
  tex << "}\\toprule $\\Delta x$ [mm]";
  for (const auto& m : ms) tex << " & " << m.tex;
  tex << "\\\\\\midrule\n";
  auto cell = [](double v) { return std::isfinite(v) ? harness::fmt(v, 3) : std::string("--"); };
  for (std::size_t k = 0; k < n; ++k) {
    tex << harness::fmt(1e3 * dx[k], 3);
    for (const auto& m : ms) tex << " & " << cell(m.scale * m.get(res[k]));
    tex << "\\\\\n";
  }
  if (by_start) {
    tex << harness::fmt(1e3 * dx[n - 1], 3) << ", start " << harness::fmt(1e3 * start_gap_other, 4) << "~mm";
    for (const auto& m : ms) tex << " & " << cell(m.scale * m.get(rs_start));
    tex << "\\\\\n";
  }
  tex << "\\midrule change, finest two [\\%]";
  for (std::size_t m = 0; m < ms.size(); ++m) tex << " & " << cell(100 * change[m]);
  tex << "\\\\\nobserved order, finest three";
  for (const auto& r : rich) tex << " & " << (r.diverging ? std::string("div.$^\\ddagger$") : cell(r.order) + (r.oscillatory ? "$^\\dagger$" : ""));
  tex << "\\\\\nGCI$_{fine}$ [\\%]";
  for (std::size_t m = 0; m < ms.size(); ++m) tex << " & " << (ms[m].unit == "s" ? std::string("--") : cell(100 * rich[m].gci_fine));
  if (by_start) {
    tex << "\\\\\nchange with the start [\\%]";
    for (std::size_t m = 0; m < ms.size(); ++m) tex << " & " << cell(100 * change_start[m]);
  }
  tex << "\\\\\n\\bottomrule\\end{tabular}\n";
  std::ofstream notes(ldir / "ladder_notes.tex");
  notes << "$^\\dagger$ the changes between the three finest rungs alternate in sign "
         "(oscillatory: the order is Celik's $|\\cdot|$ form, not a rate of convergence); "
         "$^\\ddagger$ diverging: the change between the two finest rungs is too large for any positive order of $q_0 + C\\,\\Delta x^p$.";
  std::vector<std::string> gaps;
  for (std::size_t k = 0; k < res.size(); ++k)
    if (res[k].ok)
      for (const auto& pn : s.probes)
        if (res[k].gap.at(pn) > 0) gaps.push_back(harness::fmt(1e3 * dx[k], 3) + "~mm " + pn + " " + harness::fmt(1e3 * res[k].gap.at(pn), 3) + "~ms");
  notes << " " << gap_note(gaps) << "\n";
  std::ofstream info(ldir / "ladder_info.tex");
  info << "Point \\texttt{" << harness::latex_escape(L.point) << "} at $\\Delta x$ =";
  for (std::size_t k = 0; k < n; ++k) info << (k ? ", " : " ") << harness::fmt(1e3 * dx[k], 3);
  info << "~mm, each started with the panel's pivot " << 1e3 * L.start_gap << "~mm above the water (times on the paper's clock). "
       << harness::latex_escape(L.why);
  if (by_start)
    info << " The row `" << harness::fmt(1e3 * dx[n - 1], 3) << ", start " << harness::fmt(1e3 * start_gap_other, 4) << "~mm' is the "
         << harness::latex_escape(L.start_tier) << " tier's run of the point at the finest rung's spacing (ladder.start\\_tier): the same numerics and "
            "lattice, the start alone differs; its change against the finest rung is checked as the rungs' are.";
  info << "\n";
  std::size_t n_ok = 0;
  for (const auto& r : res) n_ok += r.ok ? 1 : 0;
  std::cout << "panel-study " << base.id << " ladder: " << n_ok << " of " << res.size()
            << " rungs measured (the others not run to completion with the current configuration)\n";
  std::cout << "panel-study " << base.id << " ladder: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
  return log.failures() > 0 ? 1 : 0;
}

}  // namespace sph::app
