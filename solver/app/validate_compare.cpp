//! \file validate_compare.cpp
//! \brief [[compare]] variants of a validation case (see validate_compare.hpp).
#include "app/validate_compare.hpp"

#include "app/run_summary.hpp"

#include <cmath>
#include <fstream>
#include <iostream>

#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/latex.hpp"
#include "io/table_reader.hpp"
#include "version.hpp"

namespace sph::app::validate {

namespace fs = std::filesystem;

CachedRun run_cached(const run::CaseSpec& spec, const fs::path& run_dir, run::RunOptions opt) {
  CachedRun r;
  r.hash = io::fnv1a_hex(run::resolved_text(spec));
  validate::mark_used(run_dir.string());
  r.status = run::cached_run_status(run_dir.string(), r.hash);
  r.reused = !r.status.empty();
  if (r.reused) {
    r.ok = r.status != "failed";
    std::cout << "validate-case " << spec.id << ": reusing " << run_dir.string() << " (" << r.status << ", config_hash " << r.hash << ")\n";
    return r;
  }
  if (run::resumable_checkpoint(run_dir.string(), r.hash).empty()) fs::remove_all(run_dir);  // else: continued below
  opt.out_dir = run_dir.string();
  try {
    if (run::run_resumable(spec, opt, "validate-case " + spec.id).status == "completed") write_run_summary(opt.out_dir);
    r.ok = true;
    r.status = "completed";
  } catch (const RunError& e) {
    r.status = "failed";
    r.message = e.what();
    std::cerr << "validate-case " << spec.id << ": run failed: " << e.what() << "\n";
  }
  return r;
}

namespace {
struct Metrics {
  double peak = NAN, t_peak = NAN, impulse = NAN, noise = NAN;
};
Metrics measure(const Curve& c, Window w, double noise_width) {
  Metrics m;
  validate::peak(c, w, m.peak, m.t_peak);
  m.impulse = validate::impulse(c, w);
  const Curve smooth = validate::box_average(c, noise_width);
  double s2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    if (c.x[k] < w.lo || c.x[k] > w.hi) continue;
    const double y = std::isnan(c.y[k]) ? 0.0 : c.y[k];
    s2 += (y - smooth.y[k]) * (y - smooth.y[k]);
    ++n;
  }
  m.noise = n > 0 ? std::sqrt(s2 / n) : NAN;
  return m;
}
std::string num(double v) { return harness::fmt(v, 4); }
}  // namespace

void compare_variants(const std::vector<const toml::table*>& tables, const std::string& case_file,
                      const std::vector<std::string>& tier_overrides, const std::map<std::string, ScaledProbe>& base,
                      double t_scale, double p_scale, const fs::path& out, const run::RunOptions& opt) {
  for (std::size_t i = 0; i < tables.size(); ++i) {
    io::TableReader r(*tables[i], "compare[" + std::to_string(i) + "]");
    const std::string name = r.string("name", std::nullopt), label = r.string("label", std::nullopt);
    const std::string base_label = r.string("base_label", std::nullopt);
    const std::vector<std::string> set = r.strings("set", {}, {}), names = r.strings("series", {}, {});
    const std::vector<double> w = r.reals("window", std::nullopt, 2, -1e9, 1e9);
    const double noise_width = r.real("noise_width", std::nullopt, 0.0, 1e9, true);
    const std::string why = r.string("why", std::nullopt);
    r.finish();
    std::vector<std::string> overrides = tier_overrides;
    overrides.insert(overrides.end(), set.begin(), set.end());
    const run::CaseSpec spec = run::load_case(case_file, overrides);
    const CachedRun run = run_cached(spec, out / ("run_" + name), opt);
    std::ofstream dat(out / ("compare_" + name + ".dat"));
    dat << "# case " << spec.id << ": main run (" << base_label << ") vs variant " << name << " (" << label << "), git " << kGitSha
        << "\n# window T = [" << w[0] << ", " << w[1] << "], noise = RMS of P - box_average(P, dT = " << noise_width
        << "); variant run " << run.status << (run.message.empty() ? "" : ": " + run.message)
        << "\n# series run peak_P[-] T_of_peak[-] impulse[-] noise_RMS[-]\n";
    std::ofstream tex(out / ("compare_" + name + ".tex"));
    tex << harness::latex_escape(why) << " Window $T \\in [" << num(w[0]) << ", " << num(w[1])
        << "]$; noise = RMS of $P - \\overline{P}$, $\\overline{P}$ the box average over $\\Delta T = " << num(noise_width) << "$."
        << (run.ok ? "" : " \\textbf{The variant run failed:} " + harness::latex_escape(run.message)) << "\n\n"
        << "\\begin{tabular}{llrrrr}\\toprule\nseries & run & peak $P$ & $T$ of peak & impulse & noise RMS\\\\\\midrule\n";
    for (const auto& sname : names) {
      if (!base.count(sname)) throw InputError("compare[" + std::to_string(i) + "].series: \"" + sname + "\" is not a probe series of this case");
      const ScaledProbe& b = base.at(sname);
      Curve v = read_probe((out / ("run_" + name) / "probes.csv").string(), b.probe);
      for (std::size_t k = 0; k < v.x.size(); ++k) {
        v.x[k] *= t_scale;
        v.y[k] /= p_scale;
      }
      {
        std::ofstream o(out / ("sim_" + sname + "_" + name + ".dat"));
        o.precision(9);
        o << "# case " << spec.id << ", variant " << name << " (" << label << "), probe " << b.probe << ", config_hash " << run.hash
          << "\n# slamsph git " << kGitSha << "\n# T[-] P[-] (scaled as sim_" << sname << ".dat); nan = no data\n";
        for (std::size_t k = 0; k < v.x.size(); ++k) o << v.x[k] << " " << v.y[k] << "\n";
      }
      const Window win{w[0], w[1]};
      const Metrics mb = measure(b.sim, win, noise_width), mv = measure(v, win, noise_width);
      for (const auto& [lab, m] : {std::pair<std::string, Metrics>{base_label, mb}, {label, mv}}) {
        dat << sname << " \"" << lab << "\" " << m.peak << " " << m.t_peak << " " << m.impulse << " " << m.noise << "\n";
        tex << harness::latex_escape(sname) << " & " << harness::latex_escape(lab) << " & " << num(m.peak) << " & " << num(m.t_peak)
            << " & " << num(m.impulse) << " & " << num(m.noise) << "\\\\\n";
      }
    }
    tex << "\\bottomrule\\end{tabular}\n";
  }
}

}  // namespace sph::app::validate
