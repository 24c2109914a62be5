//! \file long_run.cpp
//! \brief Verification study long_run: the 2D hydrostatic water tank over >= 1e5 steps, once per
//! checks.toml [[run]]: the total energy E = sum_a m_a (|u_a|^2 / 2 - g . x_a + e(rho_a)), e = int_rho0^rho p / r^2 dr
//! (0 below rho0, where the cut-off clips p), and the mean bottom-row pressure every 500 steps; checked: the energy
//! change and growth from t_ref, the bottom-pressure drift, the final profile (method.md §4.1). A failed run records
//! its failure. Writes history_<run>.dat and rows_<run>.dat.
#include <array>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/study_args.hpp"
#include "io/table_reader.hpp"
#include "time/simulation.hpp"
#include "version.hpp"

namespace {
namespace fs = std::filesystem;
using sph::Real;

//! e(rho) for p = B((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma, rho >= rho0 (0 below: p clipped to 0).
Real tait_internal_energy(const sph::run::PhaseSpec& ph, Real rho) {
  if (rho <= ph.rho0) return 0.0;
  const Real B = ph.c0 * ph.c0 * ph.rho0 / ph.gamma, g = ph.gamma;
  return B * ((std::pow(rho, g - 1.0) - std::pow(ph.rho0, g - 1.0)) / ((g - 1.0) * std::pow(ph.rho0, g)) + 1.0 / rho - 1.0 / ph.rho0);
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = sph::harness::parse_study_args(argc, argv, "long_run");
    sph::io::TableReader top(args.checks, "");
    sph::io::TableReader study(*top.table("study", true), "study");
    const std::string case_file = (fs::path(args.case_dir) / study.string("case", std::nullopt)).string();
    const auto base_sets = study.strings("set", {}, {});
    const Real t_ref = study.real("t_ref", std::nullopt, 0.0, 1e3);
    const long min_steps = study.integer("min_steps", std::nullopt, 1, 100000000);
    study.finish();
    const toml::table& br = *top.table("bounds", true);
    const auto b_E = sph::harness::read_bound(br, "bounds", "energy_drift"), b_G = sph::harness::read_bound(br, "bounds", "energy_growth");
    const auto b_p = sph::harness::read_bound(br, "bounds", "pressure_drift"), b_l2 = sph::harness::read_bound(br, "bounds", "profile_l2");

    struct RunDef {
      std::string name;
      std::vector<std::string> set;
      std::string reference;  // non-empty: a reference run (why), expected to fail the growth bound
    };
    std::vector<RunDef> runs;
    for (const toml::table* t : top.tables("run")) {
      sph::io::TableReader r(*t, "run[" + std::to_string(runs.size()) + "]");
      runs.push_back({r.string("name", std::nullopt), r.strings("set", {}, {}), r.string("reference", std::string())});
      r.finish();
    }
    top.finish();
    sph::harness::CheckLog log("long_run");
    for (const auto& run : runs) {
    std::vector<std::string> sets = base_sets;
    sets.insert(sets.end(), run.set.begin(), run.set.end());
    const auto spec = sph::run::load_case(case_file, sets);
    const Real H = spec.geometry["water_depth"].value<double>().value();
    const Real g = -spec.gravity[1];
    const sph::eos::Tait eos = spec.eos(0);
    sph::Simulation<2> sim(spec, sph::cases::build_scene<2>(spec));
    const auto& ph = spec.phases[0];
    auto parts = [&] {  // kinetic, potential, internal
      const auto& f = sim.fluid();
      std::array<Real, 3> E{0, 0, 0};
      for (sph::Index a = 0; a < f.n_local; ++a) {
        E[0] += f.m[a] * 0.5 * f.u[a].squaredNorm();
        E[1] += f.m[a] * g * f.x[a][1];
        E[2] += f.m[a] * tait_internal_energy(ph, f.rho[a]);
      }
      return E;
    };
    auto energy = [&] {
      const auto E = parts();
      return E[0] + E[1] + E[2];
    };
    auto bottom = [&] {
      const auto& f = sim.fluid();
      double s = 0, n = 0;
      for (sph::Index a = 0; a < f.n_local; ++a)
        if (f.x[a][1] < spec.run.dx) s += f.p[a], n += 1;
      return s / n;
    };
    const Real M = sim.total_mass(), E_scale = 0.5 * M * g * H;
    std::ofstream hist(fs::path(args.out) / ("history_" + run.name + ".dat"));
    hist << "# slamsph long_run: " << case_file << " dx = " << spec.run.dx << " m, git " << sph::kGitSha
         << "\n# step t[s] (E-E0)/(M g H/2)[-] p_bottom/p_bottom(t_ref)[-] max|u|/sqrt(gH)[-] and the change of E's parts /(M g H/2):"
            " kinetic[-] potential[-] internal[-]\n";
    const Real E0 = energy();
    const auto P0 = parts();
    std::map<sph::Index, Real> y0;  // initial height by particle id: where the potential energy goes (rows.dat)
    for (sph::Index a = 0; a < sim.fluid().n_local; ++a) y0[sim.fluid().id[a]] = sim.fluid().x[a][1];
    Real E_ref = NAN, p_ref = NAN;
    Real growth_max = -INFINITY;  // largest E(t) - E(t_ref) of the samples (every 500 steps) after t_ref
    auto umax = [&] {
      double u = 0;
      for (const auto& v : sim.fluid().u) u = std::max(u, v.norm());
      return u / std::sqrt(g * H);
    };
    std::string failure;
    while (sim.time() < spec.run.t_end && failure.empty()) {
      try {
        sim.step();
      } catch (const sph::RunError& e) {
        failure = e.what();
        break;
      }
      if (std::isnan(E_ref) && sim.time() >= t_ref) {
        E_ref = energy();
        p_ref = bottom();
      }
      if (sim.step_count() % 500 == 0) {
        const auto P = parts();
        if (!std::isnan(E_ref)) growth_max = std::max(growth_max, P[0] + P[1] + P[2] - E_ref);
        hist << sim.step_count() << " " << sim.time() << " " << (P[0] + P[1] + P[2] - E0) / E_scale << " "
             << (std::isnan(p_ref) ? NAN : bottom() / p_ref) << " " << umax() << " " << (P[0] - P0[0]) / E_scale << " "
             << (P[1] - P0[1]) / E_scale << " " << (P[2] - P0[2]) / E_scale << "\n";
      }
    }
    const Real E1 = energy(), p1 = bottom();
    {  // mean rise of each initial row over the run, and its mean density change
      std::map<long, std::array<Real, 3>> rows;  // row -> (sum dy, sum drho/rho0, n)
      for (sph::Index a = 0; a < sim.fluid().n_local; ++a) {
        const Real yi = y0.at(sim.fluid().id[a]);
        auto& r = rows[static_cast<long>(std::floor(yi / spec.run.dx))];
        r[0] += sim.fluid().x[a][1] - yi;
        r[1] += sim.fluid().rho[a] / ph.rho0 - 1.0;
        r[2] += 1.0;
      }
      std::ofstream ro(fs::path(args.out) / ("rows_" + run.name + ".dat"));
      ro << "# slamsph long_run: per initial row, the mean rise over the run and the mean density at t_end, t_end = " << sim.time()
         << " s, git " << sph::kGitSha << "\n# y0[m] mean_dy/dx[-] mean(rho/rho0 - 1)[-] particles\n";
      for (const auto& [j, r] : rows) ro << (j + 0.5) * spec.run.dx << " " << r[0] / r[2] / spec.run.dx << " " << r[1] / r[2] << " " << r[2] << "\n";
    }
    // final profile against the exact compressible hydrostatic profile
    double num = 0, den = 0;
    const Real p_scale = eos.hydrostatic_pressure(0.0, H, g);
    for (sph::Index a = 0; a < sim.fluid().n_local; ++a) {
      const Real p_ex = eos.hydrostatic_pressure(0.0, H - sim.fluid().x[a][1], g);
      num += (sim.fluid().p[a] - p_ex) * (sim.fluid().p[a] - p_ex);
      den += p_scale * p_scale;
    }
    const std::string tag = run.name + ": ";
    if (!run.reference.empty()) {  // the growth check must be able to fail: it does on this run
      log.at_least(tag + "max over t of (E(t) - E(t_ref)) / (M g H / 2) exceeds the growth bound", std::max(growth_max, E1 - E_ref) / E_scale,
                   b_G.max, "a reference run, not a recommended configuration (" + run.reference + "): it must exceed the bound " +
                   std::to_string(b_G.max) + (failure.empty() ? "" : "; the run failed: " + failure));
      continue;
    }
    log.precondition(tag + "run completed", failure.empty(), failure.empty() ? "ran to t_end" : "the run failed: " + failure);
    log.at_least(tag + "steps run", static_cast<double>(sim.step_count()), static_cast<double>(min_steps), "a fluid at rest must stay at rest over at least 1e5 steps");
    log.at_most(tag + "|E(t_end) - E(t_ref)| / (M g H / 2)", std::fabs(E1 - E_ref) / E_scale, b_E.max, b_E.why);
    log.at_most(tag + "(E(t_end) - E(t_ref)) / (M g H / 2)", (E1 - E_ref) / E_scale, b_G.max, b_G.why);
    log.at_most(tag + "max over t of (E(t) - E(t_ref)) / (M g H / 2), every 500 steps", std::max(growth_max, E1 - E_ref) / E_scale,
                b_G.max, "no drift beyond the bound at any time, not only at t_end: " + b_G.why);
    log.at_most(tag + "|p_bottom(t_end) / p_bottom(t_ref) - 1|", std::fabs(p1 / p_ref - 1.0), b_p.max, b_p.why);
    log.at_most(tag + "pressure profile L2 / (rho g H) at t_end", std::sqrt(num / den), b_l2.max, b_l2.why);
    }
    std::cout << "long_run: " << log.records().size() - log.failures() << " passed, " << log.failures()
              << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "long_run: " << e.what() << "\n";
    return 2;
  }
}
