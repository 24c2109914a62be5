//! \file pair_kernel.cpp
//! \brief `make bench` micro-benchmark: throughput of the pair interaction (Gaussian kernel gradient +
//! pairwise Riemann solver + continuity/momentum accumulation, paper Eq. 3-5) over a 2D lattice with
//! h = 1.2 dx (about 36 neighbours), per Riemann solver and thread count.
//! A benchmark, not a test: medians of repeated runs, written to stdout and a CSV file.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "eos/tait.hpp"
#include "kernels/gaussian.hpp"
#include "riemann/registry.hpp"
#include "version.hpp"

namespace {

using sph::Real;

struct Lattice {
  int n;                        // particles per side
  Real dx;
  std::vector<Real> x, y, ux, uy, rho, p, c;
  std::vector<int> start, list;  // neighbour lists (CSR), built once
};

Lattice make_lattice(int n, Real dx, Real h) {
  Lattice L{n, dx, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  const sph::eos::Tait water(1000.0, 366.667, 7.0, true);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      L.x.push_back(i * dx);
      L.y.push_back(j * dx);
      L.ux.push_back(0.1 * std::sin(0.37 * i));
      L.uy.push_back(0.1 * std::cos(0.23 * j));
      const Real rho = 1000.0 * (1.0 + 1e-4 * std::sin(0.1 * (i + j)));
      L.rho.push_back(rho);
      L.p.push_back(water.pressure(rho));
      L.c.push_back(water.sound_speed(rho));
    }
  const int reach = static_cast<int>(std::ceil(3.0 * h / dx));
  const Real r2max = 9.0 * h * h;
  L.start.push_back(0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      for (int jj = std::max(0, j - reach); jj <= std::min(n - 1, j + reach); ++jj)
        for (int ii = std::max(0, i - reach); ii <= std::min(n - 1, i + reach); ++ii) {
          if (ii == i && jj == j) continue;
          const Real ddx = (i - ii) * dx, ddy = (j - jj) * dx;
          if (ddx * ddx + ddy * ddy < r2max) L.list.push_back(jj * n + ii);
        }
      L.start.push_back(static_cast<int>(L.list.size()));
    }
  return L;
}

template <class Solver>
double sweep(const Lattice& L, const Solver& solver, Real h, std::vector<Real>& drho, std::vector<Real>& ax,
             std::vector<Real>& ay) {
  const sph::kernels::Gaussian<2> W(h);
  const Real V = L.dx * L.dx;
  const int N = L.n * L.n;
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
  for (int a = 0; a < N; ++a) {
    Real d = 0, fx = 0, fy = 0;
    for (int k = L.start[a]; k < L.start[a + 1]; ++k) {
      const int b = L.list[k];
      const Real rx = L.x[a] - L.x[b], ry = L.y[a] - L.y[b];
      const Real r = std::sqrt(rx * rx + ry * ry);
      const Real ex = rx / r, ey = ry / r;
      const Real F = W.grad_factor(r);
      const sph::riemann::FaceState sL{L.rho[b], L.ux[b] * ex + L.uy[b] * ey, L.p[b], L.c[b]};
      const sph::riemann::FaceState sR{L.rho[a], L.ux[a] * ex + L.uy[a] * ey, L.p[a], L.c[a]};
      const auto s = solver(sL, sR, {h, r});
      const Real dWdr = F * r;
      d += (s.u_star - sR.u) * dWdr * V;
      fx += s.p_star * F * rx * V;
      fy += s.p_star * F * ry * V;
    }
    drho[a] = -2.0 * L.rho[a] * d;
    ax[a] = -2.0 * fx / L.rho[a];
    ay[a] = -2.0 * fy / L.rho[a];
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("usage: bench_pair_kernel [OUT.csv] (make bench runs it; default bench_pair_kernel.csv)\n");
    return 0;
  }
  const std::string csv = argc > 1 ? argv[1] : "bench_pair_kernel.csv";
  const int n = 300;  // 90 000 particles
  const Real dx = 1e-3, h = 1.2 * dx;
  const Lattice L = make_lattice(n, dx, h);
  const double pairs = static_cast<double>(L.list.size());
  std::vector<Real> drho(n * n), ax(n * n), ay(n * n);
  std::ofstream out(csv);
  out << "# slamsph make bench: pair-interaction throughput (kernel gradient + Riemann solver + accumulation),\n"
      << "# 2D lattice " << n << "x" << n << ", h = 1.2 dx, " << pairs / (n * n) << " neighbours per particle; git "
      << sph::kGitSha << "; medians of 9 sweeps\n"
      << "solver,threads,particles,median_s,pairs_per_s,particle_sweeps_per_s\n";
  std::printf("pair-kernel benchmark: %d particles, %.1f neighbours each (git %s)\n", n * n, pairs / (n * n),
              sph::kGitSha);
  std::printf("%-14s %7s %12s %14s %16s\n", "solver", "threads", "median [ms]", "pairs/s", "particle-sweeps/s");
  const int max_threads = omp_get_max_threads();
  for (const auto kind : {sph::riemann::Kind::pvrs_limited, sph::riemann::Kind::pvrs, sph::riemann::Kind::central}) {
    for (int threads = 1; threads <= max_threads; threads *= 2) {
      omp_set_num_threads(threads);
      std::vector<double> times;
      for (int rep = 0; rep < 9; ++rep)
        times.push_back(sph::riemann::visit({kind, 0.03}, [&](auto solver) { return sweep(L, solver, h, drho, ax, ay); }));
      std::sort(times.begin(), times.end());
      const double med = times[times.size() / 2];
      std::printf("%-14s %7d %12.2f %14.3e %16.3e\n", sph::riemann::to_string(kind).c_str(), threads, 1e3 * med,
                  pairs / med, n * n / med);
      out << sph::riemann::to_string(kind) << "," << threads << "," << n * n << "," << med << "," << pairs / med
          << "," << n * n / med << "\n";
    }
  }
  std::printf("written: %s\n", csv.c_str());
  return 0;
}
