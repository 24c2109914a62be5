//! \file hydrostatic_tank.cpp
//! \brief Verification study hydrostatic_tank (method.md §4.1): a 2D tank with Adami dummy walls, water
//! only, water under air, and a tank accelerating upwards (the (g - a) term of Eq. 9). After t_end the
//! pressure profile must match the exact compressible hydrostatic profile (Tait::hydrostatic_pressure,
//! g_eff = g + a), the bottom row too, with spurious speeds below 1 % of sqrt(g H), no fluid particle
//! inside a wall and no particle crossing the air-water interface. Bounds: checks.toml.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/study_args.hpp"
#include "harness/convergence.hpp"
#include "io/table_reader.hpp"
#include "time/simulation.hpp"
#include "version.hpp"

namespace {
using sph::Real;
using sph::harness::Bound;
}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  try {
    const sph::harness::StudyArgs args = sph::harness::parse_study_args(argc, argv, "hydrostatic_tank");
    const std::string& out = args.out;
    const std::string& case_dir = args.case_dir;
    const toml::table& checks = args.checks;
    sph::io::TableReader top(checks, "");
    sph::io::TableReader study(*top.table("study", true), "study");
    const auto dxs = study.reals("dx", std::nullopt, 3, 1e-6, 1.0);
    const toml::table& br = *top.table("bounds", true);
    const Bound b_profile = sph::harness::read_bound(br, "bounds", "profile_l2"), b_bottom = sph::harness::read_bound(br, "bounds", "bottom"), b_speed = sph::harness::read_bound(br, "bounds", "speed");
    std::vector<std::string> names;
    std::set<std::string> coarse_only;
    for (const auto& n : *checks["study"]["cases"].as_array()) names.push_back(n.value<std::string>().value());
    for (const auto& n : *checks["study"]["coarse_only"].as_array()) coarse_only.insert(n.value<std::string>().value());

    sph::harness::CheckLog log("hydrostatic_tank");
    std::ofstream table(fs::path(out) / "errors.dat");
    table << "# slamsph hydrostatic_tank at t_end, git " << sph::kGitSha << "\n"
          << "# case dx[m] profile_L2[-] bottom_err[-] max_speed/sqrt(gH)[-] n_water n_air wall[s] steps\n";
    for (const auto& name : names) {
      std::vector<double> used_dx, prof_err;
      const std::size_t levels = coarse_only.count(name) ? 2 : dxs.size();
      for (std::size_t k = 0; k < levels; ++k) {
        char set_dx[64];
        std::snprintf(set_dx, sizeof set_dx, "run.dx=%.17g", dxs[k]);
        std::string file = name;  // a [study.variants] entry runs another case file with --set overrides
        std::vector<std::string> sets{set_dx};
        if (const toml::table* v = checks["study"]["variants"][name].as_table()) {
          sph::io::TableReader vr(*v, "study.variants." + name);
          file = vr.string("case", std::nullopt);
          for (const auto& o : vr.strings("set", {}, {})) sets.push_back(o);
          vr.finish();
        }
        const auto spec = sph::run::load_case((fs::path(case_dir) / (file + ".toml")).string(), sets);
        sph::io::TableReader geo(spec.geometry, "geometry");
        const Real W = spec.geometry["width"].value<double>().value();
        const Real H = spec.geometry["water_depth"].value<double>().value();
        const Real Ha = spec.geometry["air_depth"].value_or(0.0);
        Real a_y = 0.0;
        if (auto acc = spec.geometry["acceleration"].as_array()) a_y = (*acc)[1].value<double>().value();
        const Real g_eff = -spec.gravity[1] + a_y;
        const auto t0 = std::chrono::steady_clock::now();
        sph::Simulation<2> sim(spec, sph::cases::build_scene<2>(spec));
        std::ofstream hist(fs::path(out) / ("bottom_" + name + "_dx" + std::to_string(k) + ".dat"));
        hist << "# hydrostatic_tank " << name << " dx = " << dxs[k] << " m: mean bottom-row pressure / exact, git " << sph::kGitSha
             << "\n# t[s] p_bottom/p_exact[-]\n";
        const sph::eos::Tait eos_w = spec.eos(0);
        const sph::eos::Tait eos_a = spec.eos(spec.phases.size() > 1 ? 1 : 0);
        const Real p_i = Ha > 0 ? eos_a.hydrostatic_pressure(0.0, Ha, g_eff) : 0.0;
        auto bottom_ratio = [&] {
          double s = 0, n = 0;
          const auto& f = sim.fluid();
          const Real y_floor = sim.walls().size() ? 0.5 * a_y * sim.time() * sim.time() : 0.0;  // the tank's bottom moves with it
          for (sph::Index a = 0; a < f.n_local; ++a)
            if (f.phase[a] == 0 && f.x[a][1] - y_floor < spec.run.dx) {
              s += f.p[a] / eos_w.hydrostatic_pressure(p_i, H - (f.x[a][1] - y_floor), g_eff);
              n += 1;
            }
          return s / n;
        };
        long next = 0;
        while (sim.time() < spec.run.t_end) {
          if (sim.step_count() >= next) {
            hist << sim.time() << " " << bottom_ratio() << "\n";
            next += 50;
          }
          sim.step();
        }
        hist << sim.time() << " " << bottom_ratio() << "\n";
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // profile error, inside-wall and interface-crossing counts
        const auto& f = sim.fluid();
        const Real y_floor = 0.5 * a_y * sim.time() * sim.time();
        const Real p_scale = eos_w.hydrostatic_pressure(p_i, H, g_eff);
        double num = 0, den = 0, umax = 0;
        long n_inside_wall = 0, n_air_below = 0, n_water_above = 0, n_w = 0, n_a = 0;
        std::ofstream prof(fs::path(out) / ("profile_" + name + "_dx" + std::to_string(k) + ".dat"));
        prof << "# hydrostatic_tank " << name << " dx = " << dxs[k] << " m, t = " << sim.time() << " s, git " << sph::kGitSha
             << "\n# y_above_floor[m] p[Pa] p_exact[Pa] phase\n";
        for (sph::Index a = 0; a < f.n_local; ++a) {
          const Real x = f.x[a][0], y = f.x[a][1] - y_floor;
          const bool water = f.phase[a] == 0;
          const Real p_ex = water ? eos_w.hydrostatic_pressure(p_i, H - y, g_eff) : eos_a.hydrostatic_pressure(0.0, H + Ha - y, g_eff);
          prof << y << " " << f.p[a] << " " << p_ex << " " << f.phase[a] << "\n";
          if (water) {
            num += (f.p[a] - p_ex) * (f.p[a] - p_ex);
            den += p_scale * p_scale;
            umax = std::max(umax, (f.u[a] - sph::Vec<2>(0.0, a_y * sim.time())).norm());
            ++n_w;
            if (y > H + 0.5 * spec.run.dx) ++n_water_above;
          } else {
            ++n_a;
            if (y < H - 0.5 * spec.run.dx) ++n_air_below;
          }
          if (x < 0 || x > W || y < 0 || (Ha > 0 && y > H + Ha)) ++n_inside_wall;
        }
        const double l2 = std::sqrt(num / den);
        const double bottom = std::fabs(bottom_ratio() - 1.0);
        const double speed = umax / std::sqrt(g_eff * H);
        used_dx.push_back(dxs[k]);
        prof_err.push_back(l2);
        table << name << " " << dxs[k] << " " << l2 << " " << bottom << " " << speed << " " << n_w << " " << n_a << " " << wall << " "
              << sim.step_count() << "\n";
        const std::string tag = name + " dx=" + sph::harness::fmt(dxs[k], 3) + ": ";
        if (k + 1 == levels) {
          log.at_most(tag + "pressure profile L2 / (rho g H)", l2, b_profile.max, b_profile.why);
          log.at_most(tag + "bottom-row pressure error", bottom, b_bottom.max, b_bottom.why);
          log.at_most(tag + "max |u - u_tank| / sqrt(g H)", speed, b_speed.max, b_speed.why);
        }
        log.at_most(tag + "fluid particles inside a wall", static_cast<double>(n_inside_wall), 0.0,
                    "Adami dummies must keep every fluid particle inside the tank");
        if (Ha > 0) {
          log.at_most(tag + "air particles below the interface", static_cast<double>(n_air_below), 0.0,
                      "the air-water interface stays put (no air particle below it)");
          log.at_most(tag + "water particles above the interface", static_cast<double>(n_water_above), 0.0,
                      "the interface stays put (no water particle above it)");
        }
      }
      if (used_dx.size() >= 2)
        log.holds(name + ": profile error falls with dx", sph::harness::monotone_decreasing(prof_err),
                  "method.md §4.1: the error should fall with dx (values in errors.dat)");
    }
    top.finish();
    std::cout << "hydrostatic_tank: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "hydrostatic_tank: " << e.what() << "\n";
    return 2;
  }
}
