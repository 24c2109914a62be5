//! \file engine.cpp
//! \brief `make bench`: throughput of the whole Riemann-SPH step of the paper's scheme on the 2D dam break of
//! validation/dambreak_lobovsky2014 (water, about 2e4 to 1e6 particles) and _air (about 9.4e4), on 1 and 2 threads:
//! particle-steps/s, pair evaluations/s, the split per phase, the parallel efficiency, peak RSS per particle, the rate
//! sweep's GFLOP/s against an FMA peak (docs/dev/benchmark.md). Medians of repeated timings; never a test.
//! Usage: bench_engine WATER.toml AIR.toml OUT.csv [--quick]
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "cases/builders.hpp"
#include "time/simulation.hpp"
#include "version.hpp"

namespace {
using sph::Real;

//! Floating-point operations of one fluid-fluid pair of the rate sweep (riemann_sph.hpp with
//! pvrs_limited.hpp and exp_cw.hpp), counted by hand from the source: kernel 36 (exp_cw: reduction 5,
//! polynomial 26, scale 1; argument and factor 4), r and 1/r 2, normal speeds 8, g.r and the well-balanced
//! dp 9, Riemann solver 48 (impedances, u*, sqrt(rho) x2, rho~, c_RL/2, limiter, p*), sums 11: about 114.
//! Divisions and square roots count as one each (they cost more). An estimate, stated as such.
constexpr double kFlopsPerPair = 114.0;

//! Peak double-precision rate of this machine [flop/s] on `threads` threads: independent FMA chains on
//! 512-bit (or the widest available) vectors, 2 flops per lane.
double fma_peak(int threads) {
  typedef double v8 __attribute__((vector_size(64)));
  constexpr int kChains = 12;
  constexpr long kIters = 20000000;
  double best = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    double sink = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) reduction(+ : sink)
    {
      v8 acc[kChains];
      const v8 m = {1.0 + 1e-9, 1.0 - 1e-9, 1.0 + 2e-9, 1.0 - 2e-9, 1.0 + 3e-9, 1.0 - 3e-9, 1.0 + 4e-9, 1.0 - 4e-9};
      const v8 a = m * 1e-3;
      for (int c = 0; c < kChains; ++c) acc[c] = m * (1.0 + c);
      for (long i = 0; i < kIters; ++i)
        for (int c = 0; c < kChains; ++c) acc[c] = acc[c] * m + a;
      for (int c = 0; c < kChains; ++c)
        for (int l = 0; l < 8; ++l) sink += acc[c][l];
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sink == 42.0) std::printf(" ");  // keep the result alive
    best = std::max(best, 2.0 * 8.0 * kChains * static_cast<double>(kIters) * threads / s);
  }
  return best;
}

//! Fluid-fluid and fluid-wall pairs within the support (one rate evaluation visits each once per particle).
void count_pairs(const sph::Simulation<2>& sim, long& fluid_pairs, long& wall_pairs) {
  const auto& f = sim.fluid();
  const auto& w = sim.walls();
  const Real r2 = sim.kernel().support_radius2();
  fluid_pairs = wall_pairs = 0;
  sph::Vec<2> lo = f.x[0], hi = f.x[0];
  for (const auto& x : f.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  for (const auto& x : w.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  sph::CellList<2> wall_cells(lo, hi, sim.kernel().support_radius());
  const auto& order = wall_cells.build(w.x);
  std::vector<sph::Vec<2>> xw(w.x.size());
  for (std::size_t k = 0; k < xw.size(); ++k) xw[k] = w.x[static_cast<std::size_t>(order[k])];
  for (sph::Index a = 0; a < f.n_local; ++a) {
    sim.fluid_cells().visit(f.x[a], [&](sph::Index b) { fluid_pairs += (b != a && (f.x[a] - f.x[b]).squaredNorm() < r2); });
    wall_cells.visit(f.x[a], [&](sph::Index b) { wall_pairs += ((f.x[a] - xw[static_cast<std::size_t>(b)]).squaredNorm() < r2); });
  }
}

struct Row {
  std::string label;
  double particles = 0, threads = 0, step_s = 0, rate = 0, pairs_per_s = 0, neighbours = 0, rss = 0, eff = 0;
  double rates_share = 0, shifting_share = 0, walls_share = 0, other_share = 0, gflops = 0;
};

Row measure(const std::string& label, const std::string& case_file, double dx, int threads, int steps, double t1_step) {
  char set_dx[64];
  std::snprintf(set_dx, sizeof set_dx, "run.dx=%.17g", dx);
  const auto spec = sph::run::load_case(case_file, {set_dx, "run.t_end=10.0"});
  omp_set_num_threads(threads);
  sph::Simulation<2> sim(spec, sph::cases::build_scene<2>(spec));
  for (int k = 0; k < 3; ++k) sim.step();
  std::vector<double> times;
  const sph::StepTimers before = sim.timers();
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) sim.step();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps);
  }
  const sph::StepTimers& T = sim.timers();
  const double rates = T.rates - before.rates, shifting = T.shifting - before.shifting, walls = T.walls - before.walls;
  const double total = rates + shifting + walls + (T.neighbours - before.neighbours) + (T.update - before.update) +
                       (T.bodies - before.bodies);
  std::sort(times.begin(), times.end());
  Row r;
  r.label = label;
  r.threads = threads;
  r.step_s = times[1];
  long fp = 0, wp = 0;
  count_pairs(sim, fp, wp);
  r.particles = static_cast<double>(sim.fluid().n_local);
  r.rate = r.particles / r.step_s;
  r.pairs_per_s = 2.0 * static_cast<double>(fp + wp) / r.step_s;  // two rate evaluations per step
  r.neighbours = static_cast<double>(fp + wp) / r.particles;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  r.rss = static_cast<double>(ru.ru_maxrss) * 1024.0 / (r.particles + static_cast<double>(sim.walls().size()));
  r.eff = t1_step > 0 ? t1_step / (threads * r.step_s) : 1.0;
  r.rates_share = rates / total;
  r.shifting_share = shifting / total;
  r.walls_share = walls / total;
  r.other_share = 1.0 - r.rates_share - r.shifting_share - r.walls_share;
  // flop rate of the rate sweep alone: pairs evaluated in it per second of its own time
  r.gflops = 1e-9 * kFlopsPerPair * 2.0 * static_cast<double>(fp + wp) * 3.0 * steps / rates;
  return r;
}
}  // namespace

int bench_main(int argc, char** argv) {
  const std::string water = argc > 1 ? argv[1] : "validation/dambreak_lobovsky2014/case.toml";
  const std::string air = argc > 2 ? argv[2] : "validation/dambreak_lobovsky2014_air/case.toml";
  const std::string csv = argc > 3 ? argv[3] : "bench_engine.csv";
  const bool quick = argc > 4 && std::strcmp(argv[4], "--quick") == 0;
  const int max_threads = std::min(2, omp_get_num_procs());
  std::printf("engine benchmark, 2D dam break, paper scheme with multiphase shifting (git %s)\n", sph::kGitSha);
  const double peak1 = fma_peak(1), peak = fma_peak(max_threads);
  std::printf("FMA peak: %.1f GFLOP/s on 1 thread, %.1f on %d\n", 1e-9 * peak1, 1e-9 * peak, max_threads);
  std::printf("%-11s %9s %3s %9s %12s %10s %5s %6s %5s  %-26s %8s\n", "case", "particles", "thr", "step [ms]",
              "part.-step/s", "pairs/s", "neigh", "eff.", "B/p", "split rates/shift/walls/oth", "GFLOP/s");
  std::vector<Row> rows;
  // dx of the water dam break for about 2e4, 8e4, 3e5 and 1e6 particles (49 455 at 1.9 mm)
  std::vector<double> sizes = {2e4, 8e4, 3e5, 1e6};
  if (quick) sizes = {2e4, 8e4};
  auto run_case = [&](const std::string& label, const std::string& file, double dx, int steps) {
    double t1 = 0;
    for (int threads = 1; threads <= max_threads; ++threads) {
      Row r = measure(label, file, dx, threads, steps, t1);
      if (threads == 1) t1 = r.step_s;
      std::printf("%-11s %9.0f %3.0f %9.2f %12.3e %10.3e %5.1f %5.0f%% %5.0f  %5.0f/%4.0f/%4.0f/%4.0f %%       %8.1f\n",
                  r.label.c_str(), r.particles, r.threads, 1e3 * r.step_s, r.rate, r.pairs_per_s, r.neighbours,
                  100 * r.eff, r.rss, 100 * r.rates_share, 100 * r.shifting_share, 100 * r.walls_share,
                  100 * r.other_share, r.gflops);
      std::fflush(stdout);
      rows.push_back(r);
    }
  };
  // in increasing size (the peak RSS of the process is then that of the current case); water + air
  // (about 9.4e4 particles at dx = 3.2 mm) between 8e4 and 3e5
  for (const double n : sizes) {
    run_case("water", water, 1.9e-3 * std::sqrt(49455.0 / n), n > 5e5 ? 5 : 10);
    if (n == 8e4) run_case("water+air", air, 3.2e-3, 10);
  }
  std::ofstream out(csv);
  out << "# slamsph make bench: 2D dam break, paper scheme with multiphase shifting, git " << sph::kGitSha
      << "; medians of 3 timings of N steps after 3 warm-up steps; FMA peak " << 1e-9 * peak1 << " GFLOP/s (1 thread), "
      << 1e-9 * peak << " (" << max_threads << " threads); GFLOP/s of the rate sweep from an estimated " << kFlopsPerPair
      << " flops per pair; bytes per particle = peak RSS of the process so far (cases in increasing size) / (fluid + dummy particles)\n"
      << "case,particles,threads,median_step_s,particle_steps_per_s,pairs_per_s,neighbours_per_particle,"
         "parallel_efficiency,peak_rss_bytes_per_particle,share_rates,share_shifting,share_walls,share_other,"
         "rate_sweep_gflops,peak_gflops\n";
  for (const Row& r : rows)
    out << r.label << "," << r.particles << "," << r.threads << "," << r.step_s << "," << r.rate << "," << r.pairs_per_s
        << "," << r.neighbours << "," << r.eff << "," << r.rss << "," << r.rates_share << "," << r.shifting_share << ","
        << r.walls_share << "," << r.other_share << "," << r.gflops << "," << 1e-9 * (r.threads == 1 ? peak1 : peak) << "\n";
  std::printf("written: %s (peak RSS is that of the whole process so far: exact for the largest case, an upper "
              "bound for the rest)\n",
              csv.c_str());
  return 0;
}

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("usage: bench_engine [WATER.toml [AIR.toml [OUT.csv [--quick]]]] (make bench runs it; defaults: the two\n"
                  "  Lobovsky dam-break case files, bench_engine.csv; --quick: the 2e4 and 8e4 sizes only)\n");
      return 0;
    }
  try {
    return bench_main(argc, argv);
  } catch (const std::exception& e) {  // a bad case file or path: a message and exit 2, not an abort
    std::fprintf(stderr, "bench_engine: error: %s\n", e.what());
    return 2;
  }
}
