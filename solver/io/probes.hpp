//! \file probes.hpp
//! \brief Point pressure probes (method.md §10.6): Shepard interpolation over fluid particles of both phases,
//! p(x) = sum_f p_f W V_f / sum_f W V_f; "no data" (NaN, never a zero) when sum_f W V_f < numerics.probe_min_kernel_sum.
//! Sensors ([[probe]] diameter > 0): the mean over the face (2D a segment, 3D a disc normal to [[probe]] normal) by
//! Gauss-Legendre quadrature (GSL; 2D 8 points, 3D 4 radial x 12 angles); a point without data counts as 0 gauge while
//! another point of the face has data; no data on the whole face: nan.
#pragma once

#include <gsl/gsl_integration.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "time/simulation.hpp"

namespace sph::io {

template <int D>
Real probe_pressure(const Simulation<D>& sim, const Vec<D>& x, Real min_kernel_sum) {
  const Fluid<D>& f = sim.fluid();
  const auto& W = sim.kernel();
  const Real r2_max = W.support_radius() * W.support_radius();
  Real sum_WV = 0.0, sum_pWV = 0.0;
  sim.fluid_cells().visit(x, [&](Index b) {
    const Real r2 = (x - f.x[b]).squaredNorm();
    if (r2 >= r2_max) return;
    const Real WV = W.W(std::sqrt(r2)) * f.m[b] / f.rho[b];
    sum_WV += WV;
    sum_pWV += f.p[b] * WV;
  });
  return sum_WV >= min_kernel_sum && sum_WV > 0.0 ? sum_pWV / sum_WV : std::numeric_limits<Real>::quiet_NaN();
}

//! The quadrature points of a sensor face: offsets from its centre [m] and weights (summing to 1);
//! diameter 0: the single point {0, 1}.
template <int D>
std::vector<std::pair<Vec<D>, Real>> sensor_stencil(const Vec<D>& normal, Real diameter) {
  std::vector<std::pair<Vec<D>, Real>> out;
  if (!(diameter > 0.0) || D == 1) {
    out.emplace_back(Vec<D>::Zero(), 1.0);
    return out;
  }
  const Vec<D> n = normal.normalized();
  const Real R = 0.5 * diameter;
  if constexpr (D == 2) {
    const Vec<2> t(-n[1], n[0]);
    const std::size_t m = 8;
    gsl_integration_glfixed_table* gl = gsl_integration_glfixed_table_alloc(m);
    for (std::size_t i = 0; i < m; ++i) {
      double s = 0, w = 0;
      gsl_integration_glfixed_point(-R, R, i, &s, &w, gl);
      out.emplace_back(s * t, w / diameter);  // mean over the segment: (1/d) int p ds
    }
    gsl_integration_glfixed_table_free(gl);
  } else if constexpr (D == 3) {
    // two unit vectors spanning the face
    const Vec<3> a = std::fabs(n[0]) < 0.9 ? Vec<3>::UnitX() : Vec<3>::UnitY();
    const Vec<3> e1 = (a - a.dot(n) * n).normalized(), e2 = n.cross(e1);
    const std::size_t m_r = 4, m_t = 12;
    gsl_integration_glfixed_table* gl = gsl_integration_glfixed_table_alloc(m_r);
    const Real pi = std::acos(-1.0);
    for (std::size_t i = 0; i < m_r; ++i) {
      double r = 0, w = 0;
      gsl_integration_glfixed_point(0.0, R, i, &r, &w, gl);
      for (std::size_t j = 0; j < m_t; ++j) {
        const Real th = 2.0 * pi * (static_cast<Real>(j) + 0.5) / static_cast<Real>(m_t);
        // mean over the disc: (1/(pi R^2)) int int p r dr dtheta
        out.emplace_back(r * (std::cos(th) * e1 + std::sin(th) * e2), w * r * (2.0 * pi / static_cast<Real>(m_t)) / (pi * R * R));
      }
    }
    gsl_integration_glfixed_table_free(gl);
  }
  return out;
}

//! The sensor reading: the weighted mean of probe_pressure at x(offset) for the stencil's points, where
//! `at(offset)` places a point (fixed, or moving with a body); see the file comment for points without data.
template <int D, class At>
Real sensor_pressure(const Simulation<D>& sim, const std::vector<std::pair<Vec<D>, Real>>& stencil, const At& at, Real min_kernel_sum) {
  if (stencil.size() == 1) return probe_pressure(sim, at(stencil[0].first), min_kernel_sum);
  Real sum = 0.0;
  bool any = false;
  for (const auto& [off, w] : stencil) {
    const Real p = probe_pressure(sim, at(off), min_kernel_sum);
    if (std::isnan(p)) continue;
    any = true;
    sum += w * p;
  }
  return any ? sum : std::numeric_limits<Real>::quiet_NaN();
}

}  // namespace sph::io
