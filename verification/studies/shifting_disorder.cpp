//! \file shifting_disorder.cpp
//! \brief Verification study shifting_disorder (seed Eq. 14, method.md §7): the Lobovsky dam break at a coarse
//! dx, once per checks.toml [[run]] (no shifting; the default shifting, checked; no density update, reported). At each
//! sample time, over the bulk water particles (interior, no surface or splash particle within 3h): the standard
//! deviation of div r and the RMS of h |grad C|; at the last, both lower with shifting than without (checks.toml).
//! Writes disorder.dat, disorder.tex and particles_<run>_t<t>.dat.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/latex.hpp"
#include "harness/study_args.hpp"
#include "io/table_reader.hpp"
#include "time/simulation.hpp"
#include "version.hpp"

namespace {
namespace fs = std::filesystem;
using sph::Real;

struct Disorder {
  double std_div_r = 0, rms_gradC = 0;
  long n = 0;
};

Disorder measure(sph::Simulation<2>& sim, const fs::path& dump) {
  sim.detect_surface();
  const auto& s = sim.surface();
  double sum = 0, sum2 = 0, g2 = 0;
  Disorder d;
  // the bulk: interior water particles with no surface or splash particle within the support 3h (the
  // layers just beneath a free surface have a lower div r by construction: 1.796, 1.987; method.md §7.3)
  const auto& f = sim.fluid();
  const Real r2 = sim.kernel().support_radius() * sim.kernel().support_radius();
  std::vector<char> bulk(s.cls.size(), 0);
  for (std::size_t i = 0; i < s.cls.size(); ++i) bulk[i] = s.cls[i] == sph::physics::SurfaceClass::interior;
  for (std::size_t j = 0; j < s.cls.size(); ++j) {
    if (s.cls[j] != sph::physics::SurfaceClass::surface && s.cls[j] != sph::physics::SurfaceClass::splash) continue;
    for (std::size_t i = 0; i < s.cls.size(); ++i)
      if (bulk[i] && (f.x[i] - f.x[j]).squaredNorm() < r2) bulk[i] = 0;
  }
  std::ofstream o(dump);
  o << "# slamsph shifting_disorder particles at t = " << sim.time() << " s, git " << sph::kGitSha
    << "\n# x[m] y[m] class(0 interior,1 surface,2 splash,-1 light) bulk(1) div_r[-] h|grad_C|[-]\n";
  for (std::size_t i = 0; i < s.cls.size(); ++i)
    o << f.x[i][0] << " " << f.x[i][1] << " " << static_cast<int>(s.cls[i]) << " " << static_cast<int>(bulk[i]) << " " << s.div_r[i]
      << " " << sim.h() * s.grad_C[i].norm() << "\n";
  for (std::size_t i = 0; i < s.cls.size(); ++i) {
    if (!bulk[i]) continue;
    sum += s.div_r[i];
    sum2 += s.div_r[i] * s.div_r[i];
    g2 += (sim.h() * s.grad_C[i]).squaredNorm();
    ++d.n;
  }
  if (d.n == 0) return d;
  const double mean = sum / static_cast<double>(d.n);
  d.std_div_r = std::sqrt(std::max(0.0, sum2 / static_cast<double>(d.n) - mean * mean));
  d.rms_gradC = std::sqrt(g2 / static_cast<double>(d.n));
  return d;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = sph::harness::parse_study_args(argc, argv, "shifting_disorder");
    sph::io::TableReader top(args.checks, "");
    sph::io::TableReader study(*top.table("study", true), "study");
    const std::string case_file = (fs::path(args.case_dir) / study.string("case", std::nullopt)).string();
    const auto sets = study.strings("set", {}, {});
    const auto samples = study.reals("samples", std::nullopt, 4, 0.0, 100.0);
    study.finish();
    struct RunDef {
      std::string name;
      std::vector<std::string> set;
      bool checked;
    };
    std::vector<RunDef> runs;
    for (const toml::table* t : top.tables("run")) {
      sph::io::TableReader r(*t, "run[" + std::to_string(runs.size()) + "]");
      runs.push_back({r.string("name", std::nullopt), r.strings("set", {}, {}), r.boolean("checked", false)});
      r.finish();
    }
    if (runs.size() < 2) throw sph::InputError("checks.toml: at least two [[run]] tables (a reference and a shifted run)");
    const toml::table& br = *top.table("bounds", true);
    const auto b_div = sph::harness::read_bound(br, "bounds", "ratio_div_r");
    const auto b_grad = sph::harness::read_bound(br, "bounds", "ratio_gradC");
    top.finish();

    std::vector<std::vector<Disorder>> res(runs.size());
    for (std::size_t k = 0; k < runs.size(); ++k) {
      std::vector<std::string> s = sets;
      s.insert(s.end(), runs[k].set.begin(), runs[k].set.end());
      auto spec = sph::run::load_case(case_file, s);
      sph::Simulation<2> sim(spec, sph::cases::build_scene<2>(spec));
      for (Real ts : samples) {
        while (sim.time() < ts - 1e-12) sim.step();  // measured at the first step end at or after ts
        char name[96];
        std::snprintf(name, sizeof name, "particles_%s_t%.2f.dat", runs[k].name.c_str(), ts);
        res[k].push_back(measure(sim, fs::path(args.out) / name));
      }
    }
    sph::harness::CheckLog log("shifting_disorder");
    std::ofstream o(fs::path(args.out) / "disorder.dat");
    o << "# slamsph shifting_disorder: dam break (" << case_file << "), bulk water particles (interior, no surface particle within 3h), git "
      << sph::kGitSha << "\n# t[s]";
    for (const auto& r : runs) o << " std_div_r_" << r.name << "[-]";
    for (const auto& r : runs) o << " rms_h_gradC_" << r.name << "[-]";
    for (const auto& r : runs) o << " n_bulk_" << r.name;
    o << "\n";
    for (std::size_t j = 0; j < samples.size(); ++j) {
      o << samples[j];
      for (const auto& r : res) o << " " << r[j].std_div_r;
      for (const auto& r : res) o << " " << r[j].rms_gradC;
      for (const auto& r : res) o << " " << r[j].n;
      o << "\n";
    }
    std::ofstream tex(fs::path(args.out) / "disorder.tex");
    tex << "\\begin{tabular}{l" << std::string(2 * runs.size(), 'r') << "}\\toprule & \\multicolumn{" << runs.size()
        << "}{c}{std$(\\nabla\\cdot\\mathbf r)$} & \\multicolumn{" << runs.size() << "}{c}{RMS $h|\\nabla C|$}\\\\\n$t$ [s]";
    for (int m = 0; m < 2; ++m)
      for (const auto& r : runs) tex << " & \\texttt{" << sph::harness::latex_escape(r.name) << "}";
    tex << "\\\\\\midrule\n";
    for (std::size_t j = 0; j < samples.size(); ++j) {
      tex << samples[j];
      for (const auto& r : res) tex << " & " << sph::harness::fmt(r[j].std_div_r, 3);
      for (const auto& r : res) tex << " & " << sph::harness::fmt(r[j].rms_gradC, 3);
      tex << "\\\\\n";
    }
    tex << "\\bottomrule\\end{tabular}\n";
    const std::string at = "t = " + sph::harness::fmt(samples.back(), 3) + " s: ";
    for (std::size_t k = 1; k < runs.size(); ++k) {
      if (!runs[k].checked) continue;
      const std::string tag = at + runs[k].name + " / " + runs[0].name + ": ";
      log.at_most(tag + "std(div r)", res[k].back().std_div_r / res[0].back().std_div_r, b_div.max, b_div.why);
      log.at_most(tag + "RMS(h |grad C|)", res[k].back().rms_gradC / res[0].back().rms_gradC, b_grad.max, b_grad.why);
    }
    std::cout << "shifting_disorder: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "shifting_disorder: " << e.what() << "\n";
    return 2;
  }
}
