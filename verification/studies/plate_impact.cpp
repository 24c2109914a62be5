//! \file plate_impact.cpp
//! \brief Verification study plate_impact (cases.md §A): the flat plate driven at a constant
//! U = 5.5 m/s into still water without air, from contact (impulsive start). Before edge relief reaches
//! the centre (l/(2c)) the centre pressure is the exact 1D Tait piston value 1.030 rho0 c0 U (method.md
//! §3.1), at every dx of checks.toml. Runs the case
//! through run::run_case (the `slamsph run` path) and reads probes.csv. Bounds: checks.toml.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "exact/riemann_tait.hpp"
#include "harness/checks.hpp"
#include "harness/study_args.hpp"
#include "io/table_reader.hpp"
#include "run/runner.hpp"
#include "version.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using sph::Real;
  try {
    const sph::harness::StudyArgs args = sph::harness::parse_study_args(argc, argv, "plate_impact");
    const std::string& out = args.out;
    const std::string& case_dir = args.case_dir;
    const toml::table& checks = args.checks;
    sph::io::TableReader top(checks, "");
    sph::io::TableReader pl(*top.table("plateau", true), "plateau");
    const double tol = pl.real("rel_tol", std::nullopt, 0, 1), window = pl.real("window", std::nullopt, 0, 1);
    const std::string why = pl.string("why", std::nullopt);
    const std::vector<Real> dxs = pl.real_list("dx", std::nullopt, 1e-5, 1.0);
    sph::harness::CheckLog log("plate_impact");
    std::ostringstream report;
    for (const Real dx : dxs) {
      const std::string tag = "dx" + sph::harness::fmt(dx);
      const auto spec = sph::run::load_case((fs::path(case_dir) / "plate.toml").string(), {"run.dx=" + sph::harness::fmt(dx, 17)});
      sph::run::RunOptions opt;
      opt.out_dir = (fs::path(out) / tag).string();
      opt.quiet = true;
      sph::run::run_case(spec, opt);

      const auto& w = spec.phases[0];
      const Real U = -spec.bodies[0].velocity[1];
      const sph::exact::TaitFluid fluid{w.rho0, w.c0, w.gamma};
      const Real p_exact = sph::exact::TaitRiemann({fluid, w.rho0, U}, {fluid, w.rho0, -U}).star().p_star;
      const Real gap = std::floor(spec.geometry["gap"].value<double>().value() / dx + 1e-9) * dx;
      const Real t0 = gap / U;  // prescribed constant velocity: impact instant (0: the plate starts in contact)
      std::ifstream in(fs::path(opt.out_dir) / "probes.csv");
      std::ofstream dat(fs::path(out) / ("pressure_" + tag + ".dat"));
      dat << "# plate_impact: centre pressure, dx = " << dx << " m, impact at t0 = " << t0 << " s, exact piston p* = " << p_exact
          << " Pa, git " << sph::kGitSha << "\n# t-t0[s] p_centre[Pa] p/p_exact[-]\n";
      std::string line;
      double sum = 0, n = 0, p_max = 0;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 't') continue;
        std::stringstream ss(line);
        std::string a, b;
        std::getline(ss, a, ',');
        std::getline(ss, b, ',');
        const double t = std::strtod(a.c_str(), nullptr) - t0, p = std::strtod(b.c_str(), nullptr);
        dat << t << " " << p << " " << p / p_exact << "\n";
        if (t > 0.15 * window && t < window && std::isfinite(p)) { sum += p; n += 1; p_max = std::max(p_max, p); }
      }
      log.near_rel("dx = " + sph::harness::fmt(dx) + " m: mean centre pressure over [0.15, 1] l/(2c) after contact [Pa]",
                   n > 0 ? sum / n : NAN, p_exact, tol, why);
      if (dx == dxs.front())
        log.near_rel("exact piston value / (rho0 c0 U)", p_exact / (w.rho0 * w.c0 * U), 1.030, 5e-4,
                     "method.md §3.1: 1.030 at Ma = 0.015 (3 digits)");
      report << "plate_impact: dx = " << dx << " m: mean " << sum / n << " Pa, max " << p_max << " Pa, exact " << p_exact << " Pa\n";
    }
    std::cout << report.str();
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "plate_impact: " << e.what() << "\n";
    return 2;
  }
}
