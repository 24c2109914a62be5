//! \file test_pressure_gradient.cpp
//! \brief The renormalised pressure gradient of numerics.u_star_dp = "renormalised"
//! (solver/physics/pressure_gradient.hpp) on a jittered 2D block of particles with free edges: it must
//! reproduce a linear pressure field to round-off wherever it is used, the kernel truncated at an edge
//! included (that is the point of the renormalisation: the hydrostatic tank's free surface), and fall back
//! to rho g only where det B is small (the block's corners, a quarter kernel).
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
  sph::physics::renormalised_pressure_gradient(f, cells, W, g, V, grad);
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

}  // namespace
