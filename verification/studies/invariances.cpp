//! \file invariances.cpp
//! \brief Verification study invariances: symmetries and conservation of the Riemann-SPH engine.
//! (1) mirror: a 1D problem and its mirror image (x -> -x, L <-> R, u -> -u) agree particle by particle;
//! (2) the same 2D (and 3D, with a 6-DOF body) run with 1, 2, 3 OpenMP threads is identical bit for bit (gather sums in fixed order);
//! (3) particle count, ids and masses are unchanged; (4) without walls and gravity the linear momentum
//! P = sum m u is conserved to round-off (antisymmetric pair force, p*_ab = p*_ba, method.md §1.1).
#include <omp.h>

#include <chrono>
#include <cmath>
#include <type_traits>
#include <cstdio>
#include <cstring>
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

using sph::Index;
using sph::Real;
namespace fs = std::filesystem;

using sph::harness::Bound;
std::vector<std::string> names(const toml::table& t, const char* key) {
  std::vector<std::string> out;
  for (const auto& n : *t["study"][key].as_array()) out.push_back(n.value<std::string>().value());
  return out;
}
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

//! The fluid fields reordered by permanent id (slot k holds particle id k); ok = ids are 0..N-1, each once.
template <int D>
struct ById {
  std::vector<sph::Vec<D>> x, u;
  std::vector<Real> rho, p, c, m;
  std::vector<int> phase;
  bool ok = true;
};
template <int D>
ById<D> by_id(const sph::Fluid<D>& f) {
  const std::size_t N = static_cast<std::size_t>(f.n_local);
  ById<D> s;
  s.x.resize(N);
  s.u.resize(N);
  s.rho.assign(N, NAN);
  s.p.resize(N);
  s.c.resize(N);
  s.m.resize(N);
  s.phase.resize(N);
  std::vector<char> seen(N, 0);
  for (std::size_t a = 0; a < N; ++a) {
    const Index k = f.id[a];
    if (k < 0 || static_cast<std::size_t>(k) >= N || seen[static_cast<std::size_t>(k)]) {
      s.ok = false;
      continue;
    }
    const std::size_t i = static_cast<std::size_t>(k);
    seen[i] = 1;
    s.x[i] = f.x[a];
    s.u[i] = f.u[a];
    s.rho[i] = f.rho[a];
    s.p[i] = f.p[a];
    s.c[i] = f.c[a];
    s.m[i] = f.m[a];
    s.phase[i] = f.phase[a];
  }
  return s;
}
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

//! Neumaier (compensated) sum: the measured momentum drift is the engine's, not the sum's round-off.
struct Compensated {
  double s = 0, c = 0;
  void add(double v) {
    const double t = s + v;
    c += std::fabs(s) >= std::fabs(v) ? (s - t) + v : (v - t) + s;
    s = t;
  }
  double value() const { return s + c; }
};

//! Conservation record of one run: particle count, ids, per-id masses, total_mass(), momentum.
template <int D>
struct Conservation {
  ById<D> start;
  double M0 = 0, mass_drift = 0, S_max = 0, dP_max = 0;
  sph::Vec<D> P0 = sph::Vec<D>::Zero();
  bool ids_ok = true, masses_ok = true;
  explicit Conservation(const sph::Simulation<D>& sim) : start(by_id(sim.fluid())), M0(sim.total_mass()) {
    P0 = momentum(sim.fluid(), nullptr);
    sample(sim);
  }
  static sph::Vec<D> momentum(const sph::Fluid<D>& f, double* S) {
    sph::Vec<D> P;
    Compensated s_abs;
    for (int d = 0; d < D; ++d) {
      Compensated s;
      for (Index a = 0; a < f.n_local; ++a) s.add(f.m[a] * f.u[a][d]);
      P[d] = s.value();
    }
    for (Index a = 0; a < f.n_local; ++a) s_abs.add(f.m[a] * f.u[a].norm());
    if (S) *S = s_abs.value();
    return P;
  }
  //! Returns |P - P0| [kg m/s per unit depth^(3-D)] now.
  double sample(const sph::Simulation<D>& sim) {
    double S = 0;
    const double dP = (momentum(sim.fluid(), &S) - P0).norm();
    S_max = std::max(S_max, S);
    dP_max = std::max(dP_max, dP);
    mass_drift = std::max(mass_drift, std::fabs(sim.total_mass() - M0) / M0);
    return dP;
  }
  void finish(const sph::Simulation<D>& sim) {
    sample(sim);
    const ById<D> now = by_id(sim.fluid());
    ids_ok = ids_ok && now.ok && start.ok && now.m.size() == start.m.size();
    masses_ok = masses_ok && same_bits(now.m, start.m) && same_bits(now.phase, start.phase);
  }
  double momentum_rel() const { return S_max > 0 ? dP_max / S_max : dP_max; }
};

//! --set overrides turning a shock_tube_1d case into its mirror image.
std::vector<std::string> mirror_overrides(const sph::run::CaseSpec& s) {
  const toml::table& g = s.geometry;
  auto side = [&](const char* key) {
    const toml::table& t = *g.get_as<toml::table>(key);
    return "{ phase = \"" + t["phase"].value_or(s.phases[0].name) + "\", rho = " + num(t["rho"].value<double>().value()) +
           ", u = " + num(-t["u"].value_or(0.0)) + " }";
  };
  return {"geometry.x_interface=" + num(-g["x_interface"].value_or(0.0)),
          "geometry.x_min=" + num(-g["x_max"].value<double>().value()),
          "geometry.x_max=" + num(-g["x_min"].value<double>().value()),
          "geometry.left=" + side("right"),
          "geometry.right=" + side("left"),
          "domain.min=[" + num(-s.domain_max[0]) + "]",
          "domain.max=[" + num(-s.domain_min[0]) + "]"};
}

//! Max over the particles of the mirror difference (id k <-> N-1-k), each field on its own round-off scale:
//! |x + x'|/max|x|, |u + u'|/c_a, |rho - rho'|/rho_a, |p - p'|/(rho_a c_a^2) (acoustic scales: a density
//! change eps rho changes u by eps c and p by eps rho c^2); also counts the values not bit-mirrored.
struct MirrorDiff {
  double x = 0, u = 0, rho = 0, p = 0;
  long n_bits_differ = 0;
  double worst() const { return std::max(std::max(x, u), std::max(rho, p)); }
};
MirrorDiff mirror_diff(const sph::Simulation<1>& A, const sph::Simulation<1>& B) {
  const ById<1> a = by_id(A.fluid()), b = by_id(B.fluid());
  MirrorDiff d;
  if (!a.ok || !b.ok || a.x.size() != b.x.size()) return {INFINITY, INFINITY, INFINITY, INFINITY, -1};
  const std::size_t N = a.x.size();
  double x_scale = 0;
  for (std::size_t k = 0; k < N; ++k) x_scale = std::max(x_scale, std::fabs(a.x[k][0]));
  for (std::size_t k = 0; k < N; ++k) {
    const std::size_t j = N - 1 - k;
    const double ex = std::fabs(a.x[k][0] + b.x[j][0]), eu = std::fabs(a.u[k][0] + b.u[j][0]);
    const double er = std::fabs(a.rho[k] - b.rho[j]), ep = std::fabs(a.p[k] - b.p[j]);
    d.x = std::max(d.x, ex / x_scale);
    d.u = std::max(d.u, eu / a.c[k]);
    d.rho = std::max(d.rho, er / a.rho[k]);
    d.p = std::max(d.p, ep / (a.rho[k] * a.c[k] * a.c[k]));
    d.n_bits_differ += (ex != 0) + (eu != 0) + (er != 0) + (ep != 0);
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const sph::harness::StudyArgs args = sph::harness::parse_study_args(argc, argv, "invariances");
    const std::string& out = args.out;
    const std::string& case_dir = args.case_dir;
    const toml::table& checks = args.checks;
    sph::io::TableReader top(checks, "");
    sph::io::TableReader study(*top.table("study", true), "study");
    const long thread_steps = study.integer("thread_steps", std::nullopt, 1, 1000000);
    const long every = study.integer("sample_every", std::nullopt, 1, 1000000);
    const auto mirror_problems = names(checks, "mirror_problems"), thread_cases = names(checks, "thread_cases");
    std::vector<int> threads;
    for (const auto& n : *checks["study"]["threads"].as_array()) threads.push_back(static_cast<int>(n.value<long>().value()));
    const toml::table& br = *top.table("bounds", true);
    const Bound b_mirror = sph::harness::read_bound(br, "bounds", "mirror"), b_momentum = sph::harness::read_bound(br, "bounds", "momentum"), b_mass = sph::harness::read_bound(br, "bounds", "total_mass");
    auto path = [&](const std::string& name) { return (fs::path(case_dir) / (name + ".toml")).string(); };

    sph::harness::CheckLog log("invariances");
    long runs = 0, runs_ids_bad = 0, runs_masses_bad = 0;
    double mass_drift = 0;
    auto account = [&](const auto& cons) {
      ++runs;
      runs_ids_bad += !cons.ids_ok;
      runs_masses_bad += !cons.masses_ok;
      mass_drift = std::max(mass_drift, cons.mass_drift);
    };
    std::ofstream summary(fs::path(out) / "summary.dat");
    summary << "# slamsph invariances, git " << sph::kGitSha << "\n"
            << "# run steps wall[s] N mirror_max_rel[-] momentum_rel[-] values_not_bit_mirrored\n";

    // (1) mirror and (4) momentum: each 1D problem with its mirror image, stepped side by side
    for (const auto& P : mirror_problems) {
      const auto spec = sph::run::load_case(path(P), {});
      const auto spec_m = sph::run::load_case(path(P), mirror_overrides(spec));
      const auto t0 = std::chrono::steady_clock::now();
      sph::Simulation<1> A(spec, sph::cases::build_scene<1>(spec)), B(spec_m, sph::cases::build_scene<1>(spec_m));
      Conservation<1> cA(A), cB(B);
      const MirrorDiff d0 = mirror_diff(A, B);
      std::ofstream hist(fs::path(out) / ("history_" + P + ".dat"));
      hist << "# invariances " << P << ": mirror difference and momentum drift, git " << sph::kGitSha << "\n"
           << "# t[s] mirror_x/max|x| mirror_u/c mirror_rho/rho mirror_p/(rho c^2) |P-P0|/S_max(run) |P'-P0'|/S_max(mirror)\n";
      double worst = d0.worst();
      MirrorDiff d = d0;
      while (A.time() < spec.run.t_end || B.time() < spec.run.t_end) {
        if (A.time() < spec.run.t_end) A.step();
        if (B.time() < spec.run.t_end) B.step();
        const double pa = cA.sample(A), pb = cB.sample(B);
        if (A.step_count() % every == 0 || A.time() >= spec.run.t_end) {
          d = mirror_diff(A, B);
          worst = std::max(worst, d.worst());
          hist << A.time() << " " << d.x << " " << d.u << " " << d.rho << " " << d.p << " " << pa / std::max(cA.S_max, 1e-300)
               << " " << pb / std::max(cB.S_max, 1e-300) << "\n";
        }
      }
      cA.finish(A);
      cB.finish(B);
      account(cA);
      account(cB);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      summary << P << " " << A.step_count() << " " << wall << " " << A.fluid().n_local << " " << worst << " " << cA.momentum_rel()
              << " " << d.n_bits_differ << "\n"
              << P << "_mirror " << B.step_count() << " " << wall << " " << B.fluid().n_local << " " << worst << " "
              << cB.momentum_rel() << " " << d.n_bits_differ << "\n";
      log.holds(P + ": initial state mirrored exactly", d0.worst() == 0.0,
                "the builder places the mirrored particles at exactly -x (the study matches id k with N-1-k)");
      log.at_most(P + ": max relative mirror difference over the run", worst, b_mirror.max,
                  b_mirror.why + "; at t_end " + std::to_string(d.n_bits_differ) + " of " +
                      std::to_string(4 * A.fluid().n_local) + " values are not bit-mirrored");
      log.at_most(P + ": momentum drift max|P - P0| / max sum m|u|", std::max(cA.momentum_rel(), cB.momentum_rel()),
                  b_momentum.max, b_momentum.why + " (worse of the run and its mirror)");
    }

    // (2) thread-count independence, bit for bit
    const int threads_before = omp_get_max_threads();
    // a case's dimension comes from its file (2D tanks, the 3D plate with a 6-DOF body)
    auto thread_run = [&](auto dim, const std::string& file, const sph::run::CaseSpec& spec) {
      constexpr int D = decltype(dim)::value;
      const std::string C = fs::path(file).filename().string();  // "../restart/plate_3d" -> "plate_3d"
      ById<D> ref;
      Real t_ref = 0;
      long mismatched = 0, steps_done = 0;
      for (std::size_t k = 0; k < threads.size(); ++k) {
        omp_set_num_threads(threads[k]);
        const auto t0 = std::chrono::steady_clock::now();
        sph::Simulation<D> sim(spec, sph::cases::build_scene<D>(spec));
        Conservation<D> cons(sim);
        while (sim.step_count() < thread_steps && sim.time() < spec.run.t_end) {  // thread_steps, or the case's t_end first
          sim.step();
          if (sim.step_count() % every == 0) cons.sample(sim);
        }
        cons.finish(sim);
        account(cons);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const ById<D> now = by_id(sim.fluid());
        long differ = 0;
        if (k == 0) {
          ref = now;
          t_ref = sim.time();
        } else {
          differ = !same_bits(now.x, ref.x) + !same_bits(now.u, ref.u) + !same_bits(now.rho, ref.rho) +
                   !same_bits(now.p, ref.p) + !same_bits(now.c, ref.c) + !same_bits(now.m, ref.m) +
                   !same_bits(now.phase, ref.phase) + (sim.time() != t_ref);
        }
        mismatched += differ;
        steps_done = sim.step_count();
        summary << C << "_threads" << threads[k] << " " << sim.step_count() << " " << wall << " " << sim.fluid().n_local
                << " - - " << differ << "\n";
      }
      log.at_most(C + ": fields differing from the 1-thread run (" + std::to_string(threads.size() - 1) + " runs)",
                  static_cast<double>(mismatched), 0.0,
                  "x, u, rho, p, c, m, phase (sorted by id, memcmp) and t after " + std::to_string(steps_done) +
                      " steps: every sweep is a gather over a fixed neighbour order (cell_list.hpp), no reduction depends on the thread count");
    };
    auto thread_case = [&](const std::string& C, const std::string& label, const std::vector<std::string>& set) {
      const auto spec = sph::run::load_case(path(C), set);
      if (spec.dim == 3) thread_run(std::integral_constant<int, 3>{}, label, spec);
      else thread_run(std::integral_constant<int, 2>{}, label, spec);
    };
    for (const auto& C : thread_cases) thread_case(C, C, {});
    // [[thread_variant]]: a thread case with overrides (an option the plain cases do not exercise)
    for (const toml::table* t : top.tables("thread_variant")) {
      sph::io::TableReader v(*t, "thread_variant");
      const std::string C = v.string("case", std::nullopt), label = v.string("name", std::nullopt);
      const std::vector<std::string> set = v.strings("set", {}, {});
      v.finish();
      thread_case(C, label, set);
    }
    omp_set_num_threads(threads_before);

    // (3) mass and particle count, all runs
    log.at_most("runs whose ids are not a permutation of 0..N-1 (" + std::to_string(runs) + " runs)",
                static_cast<double>(runs_ids_bad), 0.0,
                "no particle is lost or duplicated (by construction: no insertion or deletion exists; guards the reordering)");
    log.at_most("runs whose per-id masses or phases changed", static_cast<double>(runs_masses_bad), 0.0,
                "fixed particle masses (paper Eq. 3: density by continuity), so the total mass is exact by construction; guards the permutations");
    log.at_most("total_mass() relative drift, max over runs", mass_drift, b_mass.max, b_mass.why);
    top.finish();
    std::cout << "invariances: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "invariances: " << e.what() << "\n";
    return 2;
  }
}
