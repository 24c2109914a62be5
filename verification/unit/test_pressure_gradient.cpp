//! \file test_pressure_gradient.cpp
//! \brief The renormalised pressure gradient of numerics.u_star_dp = "renormalised" (physics/pressure_gradient.hpp,
//! docs/method/choices.md) on a jittered 2D block with free edges: a linear pressure field reproduced to round-off
//! wherever it is used, the kernel truncated at an edge included, the rho g fallback only where det B is small (the
//! corners); with wall dummies along two sides (Adami's pressures at rest) only at the corner away from both walls.
#define BOOST_TEST_MODULE pressure_gradient
#include "unit/test_support.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "physics/pressure_gradient.hpp"

namespace {

using sph::Index;
using sph::Real;
using sph::Vec;
using sph::test::log;

BOOST_AUTO_TEST_CASE(linear_field_exact_up_to_the_free_edges) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<Real> U(-0.5, 0.5);
  const Real dx = 0.01, h = 1.2 * dx, rho = 1000.0;
  const int n = 30;
  sph::Fluid<2> f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      f.add(Vec<2>((i + 0.5 + 0.4 * U(rng)) * dx, (j + 0.5 + 0.4 * U(rng)) * dx), Vec<2>::Zero(), rho, rho * dx * dx, 0);
  const sph::kernels::Gaussian<2> W(h);
  const Real R = std::sqrt(W.support_radius2());
  sph::CellList<2> cells(Vec<2>::Constant(-R), Vec<2>::Constant(n * dx + R), R);
  const auto& order = cells.build(f.x);
  std::vector<Vec<2>> xs(f.x.size());
  for (std::size_t k = 0; k < xs.size(); ++k) xs[k] = f.x[static_cast<std::size_t>(order[k])];
  f.x = xs;
  const Vec<2> slope(123.0, -9810.0);  // Pa/m: a hydrostatic gradient and a horizontal one
  for (std::size_t a = 0; a < f.x.size(); ++a) f.p[a] = 2000.0 + slope.dot(f.x[a]);
  std::vector<Real> V(f.x.size(), dx * dx);
  const Vec<2> g(0.0, -9.81);
  std::vector<Vec<2>> grad;
  const sph::Walls<2> no_walls;
  sph::physics::renormalised_pressure_gradient(f, cells, no_walls, cells, 1, W, g, V, grad);
  Real worst = 0.0;
  long fallback = 0, fallback_off_corner = 0;
  for (std::size_t a = 0; a < f.x.size(); ++a) {
    if ((grad[a] - rho * g).norm() == 0.0) {  // the rho g fallback
      ++fallback;
      const Real ex = std::min(f.x[a][0], n * dx - f.x[a][0]), ey = std::min(f.x[a][1], n * dx - f.x[a][1]);
      fallback_off_corner += !(ex < R && ey < R);  // not within the support of two edges at once
      continue;
    }
    worst = std::max(worst, (grad[a] - slope).norm() / slope.norm());
  }
  SPH_CHECK(log().at_most("renormalised grad p of a linear field, largest relative error", worst, 1e-10,
                          "B^-1 sum (p_b - p_a) grad W V_b is exact for a linear p for any neighbour set with B invertible; "
                          "1e-10 allows the round-off of sums of about 40 terms and the 2x2 inverse"));
  SPH_CHECK(log().at_most("particles falling back to rho g outside the corners", static_cast<double>(fallback_off_corner), 0,
                          "a flat edge truncates half the kernel (det B 0.27-0.44 in the outer row > kMinDetB = 0.2): only a "
                          "corner (a quarter kernel, det B 0.09-0.12 at the corner particle) may fall back"));
  SPH_CHECK(log().at_most("particles falling back to rho g, fraction", static_cast<double>(fallback) / static_cast<double>(f.x.size()),
                          4.0 * (R / dx) * (R / dx) / (n * n),
                          "at most the four corner squares of side 3h (the particles within the support of two edges)"));
}

BOOST_AUTO_TEST_CASE(wall_dummies_complete_the_kernel) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<Real> U(-0.5, 0.5);
  const Real dx = 0.01, h = 1.2 * dx, rho = 1000.0;
  const int n = 30, n_wall = 4;  // 4 dummy rows cover the support 3h = 3.6 dx
  sph::Fluid<2> f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      f.add(Vec<2>((i + 0.5 + 0.4 * U(rng)) * dx, (j + 0.5 + 0.4 * U(rng)) * dx), Vec<2>::Zero(), rho, rho * dx * dx, 0);
  sph::Walls<2> w;  // a floor (y < 0) and a left wall (x < 0), the corner filled
  for (int i = -n_wall; i < n + n_wall; ++i)
    for (int j = -n_wall; j < n + n_wall; ++j)
      if ((i < 0 || j < 0) && i < n && j < n) w.add(Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), 0);
  w.volume = dx * dx;
  const sph::kernels::Gaussian<2> W(h);
  const Real R = std::sqrt(W.support_radius2());
  const Vec<2> lo = Vec<2>::Constant(-n_wall * dx - R), hi = Vec<2>::Constant(n * dx + R);
  sph::CellList<2> cells(lo, hi, R), wall_cells(lo, hi, R);
  auto sorted = [](sph::CellList<2>& c, const std::vector<Vec<2>>& x) {
    const auto& order = c.build(x);
    std::vector<Vec<2>> xs(x.size());
    for (std::size_t k = 0; k < xs.size(); ++k) xs[k] = x[static_cast<std::size_t>(order[k])];
    return xs;
  };
  f.x = sorted(cells, f.x);
  w.x = sorted(wall_cells, w.x);
  const Vec<2> slope(123.0, -9810.0);  // Pa/m
  for (std::size_t a = 0; a < f.x.size(); ++a) f.p[a] = 2000.0 + slope.dot(f.x[a]);
  w.p_k.resize(w.x.size());  // one phase
  for (std::size_t d = 0; d < w.x.size(); ++d) w.p_k[d] = 2000.0 + slope.dot(w.x[d]);
  std::vector<Real> V(f.x.size(), dx * dx);
  const Vec<2> g(0.0, -9.81);
  std::vector<Vec<2>> grad;
  sph::physics::renormalised_pressure_gradient(f, cells, w, wall_cells, 1, W, g, V, grad);
  Real worst = 0.0, worst_at_walls = 0.0;
  long fallback_elsewhere = 0;
  for (std::size_t a = 0; a < f.x.size(); ++a) {
    const Real x = f.x[a][0], y = f.x[a][1];
    if ((grad[a] - rho * g).norm() == 0.0) {
      fallback_elsewhere += !(n * dx - x < R && n * dx - y < R);  // only the free corner (top right) may
      continue;
    }
    const Real e = (grad[a] - slope).norm() / slope.norm();
    worst = std::max(worst, e);
    if (x < R || y < R) worst_at_walls = std::max(worst_at_walls, e);
  }
  SPH_CHECK(log().at_most("renormalised grad p with wall dummies, largest relative error", worst, 1e-10,
                          "dummies carrying the linear field's pressure keep the sum exact for a linear p; 1e-10 allows round-off"));
  SPH_CHECK(log().at_most("renormalised grad p, largest relative error within 3h of a wall", worst_at_walls, 1e-10,
                          "the particles whose kernel the walls complete are used (not the rho g fallback) and exact"));
  SPH_CHECK(log().at_most("particles falling back to rho g outside the free corner", static_cast<double>(fallback_elsewhere), 0,
                          "the walls complete the kernel at the wall corners and along the walls; only the corner away "
                          "from both walls is a quarter kernel (det B 0.09-0.12)"));
}

}  // namespace
