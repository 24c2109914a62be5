//! \file test_surface_in_rates.cpp
//! \brief The free-surface classification inside the first rate sweep (riemann_sph_rates with `detect`,
//! physics/riemann_sph.hpp) against detect_free_surface (free_surface.hpp, method.md §7.3) on a jittered water block
//! by a floor and a left wall: the same classes, normals and grad C (bit for bit alone, to round-off under air), the
//! expected surface rows; and the corrector sweep's divergence of the shifts (ShiftDivergence, the mass-consistent
//! density of method.md §7) against a brute-force sum over every water particle and dummy.
#define BOOST_TEST_MODULE surface_in_rates
#include "unit/test_support.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "physics/free_surface.hpp"
#include "physics/riemann_sph.hpp"
#include "physics/wall_dummy.hpp"
#include "riemann/pvrs.hpp"
#include "riemann/pvrs_limited.hpp"

namespace {

using sph::Index;
using sph::Real;
using sph::Vec;
using sph::test::log;
using sph::physics::SurfaceClass;

struct Comparison {
  long particles = 0, class_mismatch = 0, surface = 0, surface_off_edge = 0;
  Real normal_err = 0, gradC_err = 0;
  Real div_err = 0, div_max = 0;  //!< largest |div(delta r) of the sweep - brute force|, largest |div(delta r)|
};

//! Water block n x m (dx = 1 cm, positions jittered by +-0.2 dx), optionally air rows above it, a floor and a
//! left wall of 4 dummy rows; both detections on the same state.
Comparison compare(bool with_air) {
  std::mt19937_64 rng(with_air ? 5 : 3);
  std::uniform_real_distribution<Real> U(-0.5, 0.5);
  const Real dx = 0.01, h = 1.2 * dx;
  const int n = 30, m = 20, m_air = with_air ? 10 : 0, n_wall = 4;
  sph::Fluid<2> f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m + m_air; ++j) {
      const bool water = j < m;
      const Real rho = water ? 1000.0 : 1.0;
      f.add(Vec<2>((i + 0.5 + 0.4 * U(rng)) * dx, (j + 0.5 + 0.4 * U(rng)) * dx), Vec<2>::Zero(), rho, rho * dx * dx, water ? 0 : 1);
    }
  sph::Walls<2> w;
  for (int i = -n_wall; i < n; ++i)
    for (int j = -n_wall; j < m + m_air; ++j)
      if (i < 0 || j < 0) w.add(Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), 0);
  w.volume = dx * dx;
  const sph::kernels::Gaussian<2> W(h);
  const Real R = std::sqrt(W.support_radius2());
  const Vec<2> lo = Vec<2>::Constant(-n_wall * dx - R), hi = Vec<2>::Constant((m + m_air + n) * dx + R);
  sph::CellList<2> cells(lo, hi, R), wall_cells(lo, hi, R);
  {  // particles in cell order, as the time step keeps them (every field permuted alike)
    const auto order = cells.build(f.x);
    sph::Fluid<2> s;
    for (Index k : order) s.add(f.x[static_cast<std::size_t>(k)], f.u[static_cast<std::size_t>(k)], f.rho[static_cast<std::size_t>(k)],
                                f.m[static_cast<std::size_t>(k)], f.phase[static_cast<std::size_t>(k)]);
    f = s;
    cells.build(f.x);
    const auto& wo = wall_cells.build(w.x);
    std::vector<Vec<2>> xs(w.x.size());
    for (std::size_t k = 0; k < xs.size(); ++k) xs[k] = w.x[static_cast<std::size_t>(wo[k])];
    w.x = xs;
    w.x0 = xs;
    wall_cells.build(w.x);
  }
  const std::vector<sph::eos::Tait> eos{sph::eos::Tait(1000.0, 20.0, 7.0, true), sph::eos::Tait(1.0, 340.0, 1.4, true)};
  for (std::size_t a = 0; a < f.x.size(); ++a) eos[static_cast<std::size_t>(f.phase[a])].state(f.rho[a], f.p[a], f.c[a]);
  const Vec<2> g(0.0, -9.81);
  sph::physics::wall_dummy_pressure(w, f, cells, W, g, eos, sph::physics::DummyPressure::per_phase);
  const sph::physics::FreeSurfaceParams prm{1.5, 0.75, 0.2, 3.0 * h};

  sph::physics::SurfaceField<2> own, fused;
  std::vector<Real> scratch;
  sph::physics::detect_free_surface(f, w, cells, wall_cells, W, prm, own, scratch);

  std::vector<Real> drho;
  std::vector<Vec<2>> du, body_force;
  std::vector<sph::Angular<2>> body_torque;
  drho.resize(f.x.size());
  du.resize(f.x.size());
  sph::physics::RateScratch rs;
  sph::physics::riemann_sph_rates(f, w, cells, wall_cells, eos, W, sph::riemann::PvrsLimited{0.03}, sph::riemann::Pvrs{}, g, drho, du,
                                  std::vector<Vec<2>>{}, body_force, body_torque, true, true, static_cast<const Vec<2>*>(nullptr), rs, &prm, &fused);
  sph::physics::mark_near_surface(f, cells, prm, fused, rs.V);

  // div(delta r) for a random water shift field (air: 0), as the corrector's sweep forms it, against brute force
  std::vector<Vec<2>> dr(f.x.size(), Vec<2>::Zero());
  for (std::size_t a = 0; a < f.x.size(); ++a)
    if (f.phase[a] == 0) dr[a] = Vec<2>(U(rng), U(rng)) * (0.02 * dx);
  std::vector<Real> div(f.x.size(), -1.0);
  const sph::physics::ShiftDivergence sd{dr[0].data(), 1.0 / 1000.0, div.data()};
  sph::physics::riemann_sph_rates(f, w, cells, wall_cells, eos, W, sph::riemann::PvrsLimited{0.03}, sph::riemann::Pvrs{}, g, drho, du,
                                  std::vector<Vec<2>>{}, body_force, body_torque, true, true, static_cast<const Vec<2>*>(nullptr), rs, nullptr,
                                  static_cast<sph::physics::SurfaceField<2>*>(nullptr), &sd);
  Comparison c;
  for (std::size_t a = 0; a < f.x.size(); ++a) {
    Real ref = 0.0;  // sum_b water V_b (dr_b - dr_a) . grad_a W_ab, V_b = m_b / rho0, minus sum_walls V_w dr_a . grad_a W_aw
    if (f.phase[a] == 0) {
      for (std::size_t b = 0; b < f.x.size(); ++b) {
        const Vec<2> r_ab = f.x[a] - f.x[b];
        const Real r2 = r_ab.squaredNorm();
        if (b == a || f.phase[b] != 0 || r2 >= W.support_radius2()) continue;
        ref += f.m[b] / 1000.0 * (dr[b] - dr[a]).dot(W.grad_factor_r2(r2) * r_ab);
      }
      for (std::size_t i = 0; i < static_cast<std::size_t>(w.size()); ++i) {
        const Vec<2> r_aw = f.x[a] - w.x[i];
        const Real r2 = r_aw.squaredNorm();
        if (r2 < W.support_radius2()) ref -= w.volume * dr[a].dot(W.grad_factor_r2(r2) * r_aw);
      }
    }
    c.div_err = std::max(c.div_err, std::fabs(div[a] - ref));
    c.div_max = std::max(c.div_max, std::fabs(ref));
  }

  for (std::size_t a = 0; a < f.x.size(); ++a) {
    ++c.particles;
    c.class_mismatch += own.cls[a] != fused.cls[a];
    c.normal_err = std::max(c.normal_err, (own.normal[a] - fused.normal[a]).norm());
    c.gradC_err = std::max(c.gradC_err, h * (own.grad_C[a] - fused.grad_C[a]).norm());
    if (fused.cls[a] == SurfaceClass::surface) {
      ++c.surface;
      const Real top = m * dx - f.x[a][1], right = n * dx - f.x[a][0];
      c.surface_off_edge += !(top < 1.5 * dx || right < 1.5 * dx);  // the outer row and a half
    }
  }
  return c;
}

void check(const char* tag, const Comparison& c, Real tol, const std::string& why) {
  const std::string t = std::string(tag) + ": ";
  SPH_CHECK(log().at_most(t + "particles classed differently by the rate sweep and the own sweep", static_cast<double>(c.class_mismatch), 0,
                          "the same sums over the same neighbours: the same classes (interior, surface, splash, near-surface)"));
  SPH_CHECK(log().at_most(t + "largest difference of the unit normals", c.normal_err, tol, why));
  SPH_CHECK(log().at_most(t + "largest difference of h grad C", c.gradC_err, tol, why));
  SPH_CHECK(log().at_least(t + "surface particles found", static_cast<double>(c.surface), 45,
                           "the free top (30 particles across) and the free right side (20 rows) are lined with surface particles: "
                           "at least 45 of the 50 outer-row particles"));
  SPH_CHECK(log().at_most(t + "surface particles away from the free top and side", static_cast<double>(c.surface_off_edge), 0,
                          "the floor and the left wall complete the kernel: no surface particle there, nor inside"));
  SPH_CHECK(log().at_least(t + "largest |div(delta r)| of the test field", c.div_max, 1e-3,
                           "random shifts of up to 0.01 dx: a divergence of order 1e-2, so the comparison below is not of zeros"));
  SPH_CHECK(log().at_most(t + "largest |div(delta r)| difference, rate sweep against brute force, relative to the largest",
                          c.div_err / c.div_max, 1e-12,
                          "the same sum over the same water neighbours and dummies, grouped differently: round-off of about 40 terms"));
}

BOOST_AUTO_TEST_CASE(water_alone_identical) {
  check("water alone", compare(false), 0.0,
        "water only: the rate sweep's neighbours are the detection's, in the same order, with the same volumes: identical sums");
}

BOOST_AUTO_TEST_CASE(water_under_air_equal_to_round_off) {
  check("water under air", compare(true), 1e-12,
        "the air neighbours enter the rate sweep's sums with zero volume, which changes the grouping of the vectorised "
        "sums: round-off of about 40 terms of order 1/h (1e-12 relative)");
}

}  // namespace
