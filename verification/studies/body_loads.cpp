//! \file body_loads.cpp
//! \brief Verification study body_loads (method.md §4.1 test 3 and §5): the buoyancy of a fixed submerged
//! block (2D, rho0 g A) and cube (3D, rho0 g V), without torque; a free plate entering still water with g = 0: the
//! momentum of body + fluid conserved to round-off while no wall force acts (2D; 3D with six free degrees of freedom at
//! dt and dt/2) and, in 3D, the angular momentum to the time integration's O(dt^2). Bounds: checks.toml.
#include <cmath>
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

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using sph::Real;
  try {
    const sph::harness::StudyArgs args = sph::harness::parse_study_args(argc, argv, "body_loads");
    sph::io::TableReader top(args.checks, "");
    sph::io::TableReader br(*top.table("buoyancy", true), "buoyancy");
    const double b_tol = br.real("rel_tol", std::nullopt, 0, 1), t_max = br.real("torque_max", std::nullopt, 0, 1);
    const std::string b_why = br.string("why", std::nullopt), t_why = br.string("torque_why", std::nullopt);
    sph::io::TableReader mr(*top.table("momentum", true), "momentum");
    const double m_max = mr.real("max", std::nullopt, 0, 1);
    const std::string m_why = mr.string("why", std::nullopt);
    const double dt_3d = mr.real("dt_3d", std::nullopt, 0, 1, true);
    const double l_tol = mr.real("angular_order_tol", std::nullopt, 0, 1);
    const std::string l_why = mr.string("angular_why", std::nullopt);
    top.finish();
    sph::harness::CheckLog log("body_loads");

    {  // (1) buoyancy
      const auto spec = sph::run::load_case((fs::path(args.case_dir) / "buoyancy.toml").string(), {});
      sph::Simulation<2> sim(spec, sph::cases::build_scene<2>(spec));
      std::ofstream o(fs::path(args.out) / "buoyancy.dat");
      o << "# body_loads buoyancy: fluid force on the fixed block, git " << sph::kGitSha << "\n# t[s] F_y[N/m] torque[N]\n";
      while (sim.time() < spec.run.t_end) {
        sim.step();
        if (sim.step_count() % 20 == 0) o << sim.time() << " " << sim.bodies()[0].force[1] << " " << sim.bodies()[0].torque << "\n";
      }
      const Real g = -spec.gravity[1];
      const Real A = spec.geometry["plate_length"].value<double>().value() * spec.geometry["plate_thickness"].value<double>().value();
      const Real F_exact = spec.phases[0].rho0 * g * A;
      const auto& b = sim.bodies()[0];
      log.near_rel("buoyancy F_y / (rho0 g A)", b.force[1] / F_exact, 1.0, b_tol, b_why + " (rho0 g A = " + sph::harness::fmt(F_exact) + " N/m)");
      log.at_most("|torque| / (F L)", std::fabs(b.torque) / (F_exact * spec.geometry["plate_length"].value<double>().value()), t_max, t_why);
      log.at_most("|F_x| / F_y", std::fabs(b.force[0]) / F_exact, t_max, "symmetry: no horizontal force on a centred block");
    }
    {  // (2) momentum of body + fluid, g = 0, free plate
      const auto spec = sph::run::load_case((fs::path(args.case_dir) / "momentum.toml").string(), {});
      sph::Simulation<2> sim(spec, sph::cases::build_scene<2>(spec));
      const auto& b0 = sim.bodies()[0];
      const Real scale = b0.mass * b0.u_c.norm();
      auto total = [&] {
        sph::Vec<2> P = sim.total_momentum() + sim.bodies()[0].mass * sim.bodies()[0].u_c;
        return P;
      };
      const sph::Vec<2> P0 = total();
      double drift = 0.0, wall_force = 0.0;
      std::ofstream o(fs::path(args.out) / "momentum.dat");
      o << "# body_loads momentum: |P(t) - P(0)| / (M |U0|) for body + fluid, g = 0, git " << sph::kGitSha
        << "\n# t[s] drift_y[-] v_plate[m/s] F_y[N/m]\n";
      while (sim.time() < spec.run.t_end) {
        sim.step();
        // the y component: x and rotation are locked, so the guide absorbs the x force (an external force)
        drift = std::max(drift, std::fabs(total()[1] - P0[1]) / scale);
        o << sim.time() << " " << std::fabs(total()[1] - P0[1]) / scale << " " << sim.bodies()[0].u_c[1] << " " << sim.bodies()[0].force[1] << "\n";
      }
      (void)wall_force;
      log.at_most("max |P_y(t) - P_y(0)| / (M |U0|), body + fluid", drift, m_max,
                  m_why + "; the y component: the locked x axis takes the horizontal force as an external guide");
      log.at_least("the plate was decelerated (the test is not empty): |dU| / U0",
                   std::fabs(sim.bodies()[0].u_c[1] - b0.v0[1]) / std::fabs(b0.v0[1]), 1e-3,
                   "the plate must have exchanged momentum with the water for the conservation check to mean anything");
    }
    {  // (3) 3D buoyancy: a fixed cube, F_z = rho0 g V, no torque
      const auto spec = sph::run::load_case((fs::path(args.case_dir) / "buoyancy_3d.toml").string(), {});
      sph::Simulation<3> sim(spec, sph::cases::build_scene<3>(spec));
      std::ofstream o(fs::path(args.out) / "buoyancy_3d.dat");
      o << "# body_loads buoyancy_3d: fluid force on the fixed cube, git " << sph::kGitSha << "\n# t[s] F_z[N] |T|[N m]\n";
      while (sim.time() < spec.run.t_end) {
        sim.step();
        if (sim.step_count() % 20 == 0) o << sim.time() << " " << sim.bodies()[0].force[2] << " " << sim.bodies()[0].torque.norm() << "\n";
      }
      const Real l = spec.geometry["plate_length"].value<double>().value();
      const Real V = l * spec.geometry["plate_width"].value<double>().value() * spec.geometry["plate_thickness"].value<double>().value();
      const Real F_exact = spec.phases[0].rho0 * -spec.gravity[2] * V;
      const auto& b = sim.bodies()[0];
      log.near_rel("3D buoyancy F_z / (rho0 g V)", b.force[2] / F_exact, 1.0, b_tol,
                   b_why + "; in 3D: rho0 g V (rho0 g V = " + sph::harness::fmt(F_exact) + " N)");
      log.at_most("3D |torque| / (F L)", b.torque.norm() / (F_exact * l), t_max, t_why);
      log.at_most("3D |F_x, F_y| / F_z", b.force.head<2>().norm() / F_exact, t_max, "symmetry: no horizontal force on a centred cube");
    }
    {  // (4) 3D momentum and angular momentum of body + fluid, g = 0, 6 DOF free, at dt and dt/2
      using V3 = sph::Vec<3>;
      struct Drift {
        double P = 0, L = 0, dU = 0, omega = 0;
      };
      auto run = [&](double dt, const std::string& tag) {
        const auto spec = sph::run::load_case((fs::path(args.case_dir) / "momentum_3d.toml").string(),
                                              {"numerics.dt_fixed=" + sph::harness::fmt(dt, 17)});
        sph::Simulation<3> sim(spec, sph::cases::build_scene<3>(spec));
        auto P_total = [&] { return V3(sim.total_momentum() + sim.bodies()[0].mass * sim.bodies()[0].u_c); };
        auto L_body = [&] {
          const auto& b = sim.bodies()[0];
          return V3(b.mass * b.x_c.cross(b.u_c) + b.angular_momentum());
        };
        auto L_total = [&] {  // about the origin, fixed index order
          const auto& f = sim.fluid();
          V3 L = V3::Zero();
          for (sph::Index a = 0; a < f.n_local; ++a) L += f.m[a] * f.x[a].cross(f.u[a]);
          return V3(L + L_body());
        };
        const auto b0 = sim.bodies()[0];
        const Real scale = b0.mass * b0.u_c.norm();
        const V3 P0 = P_total(), L0 = L_total(), Lb0 = L_body();
        Drift d;
        std::ofstream o(fs::path(args.out) / ("momentum_3d_" + tag + ".dat"));
        o << "# body_loads momentum_3d, dt = " << dt << " s: |P(t) - P(0)| / (M |U0|) and |L(t) - L(0)| / |L_body(t) - L_body(0)| for body + fluid, g = 0, git "
          << sph::kGitSha << "\n# t[s] P_drift[-] L_drift[-] |omega|[1/s] w_plate[m/s]\n";
        while (sim.time() < spec.run.t_end * (1.0 - 1e-12)) {
          sim.step();
          const Real exchanged = (L_body() - Lb0).norm();
          d.P = std::max(d.P, (P_total() - P0).norm() / scale);
          d.L = exchanged > 0.0 ? (L_total() - L0).norm() / exchanged : 0.0;  // at the current (finally the end) time
          o << sim.time() << " " << (P_total() - P0).norm() / scale << " " << d.L << " " << sim.bodies()[0].omega.norm() << " "
            << sim.bodies()[0].u_c[2] << "\n";
        }
        d.dU = (sim.bodies()[0].u_c - b0.v0).norm() / b0.v0.norm();
        d.omega = sim.bodies()[0].omega.norm();
        return d;
      };
      const Drift c = run(dt_3d, "dt"), f = run(0.5 * dt_3d, "dt2");
      log.at_most("3D max |P(t) - P(0)| / (M |U0|), body + fluid, all components (dt)", c.P, m_max,
                  m_why + "; in 3D with all six degrees of freedom free (no guide: every component)");
      log.at_most("3D max |P(t) - P(0)| / (M |U0|), body + fluid, all components (dt/2)", f.P, m_max, m_why + "; the same at dt/2");
      log.near("3D angular momentum of body + fluid: order of its drift in dt", std::log2(c.L / f.L), 2.0, l_tol,
               l_why + " (drift / exchanged: " + sph::harness::fmt(c.L) + " at dt, " + sph::harness::fmt(f.L) + " at dt/2)");
      log.at_least("the 3D plate was decelerated: |dU| / |U0|", f.dU, 1e-3,
                   "the plate must have exchanged momentum with the water for the conservation check to mean anything");
      log.at_least("the 3D plate was set turning: |omega| [1/s]", f.omega, 1e-3,
                   "the tilted, off-centre impact must exert a torque for the angular-momentum check to mean anything");
    }
    std::cout << "body_loads: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "body_loads: " << e.what() << "\n";
    return 2;
  }
}
