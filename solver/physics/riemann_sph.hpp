//! \file riemann_sph.hpp
//! \brief The Riemann-SPH rates, paper Eq. 3 (method.md §1.1), in one gather sweep over fluid and wall
//! neighbours:  Drho_a/Dt = -2 rho_a sum_b (u*_ab - u_R) (dW/dr) V_b,
//!              Du_a/Dt   = g - (2/rho_a) sum_b p*_ab grad_a W_ab V_b,
//! with L = b, R = a, u_L = u_b.e_ab, u_R = u_a.e_ab, e_ab = r_ab/|r_ab|; (u*, p*) from the pairwise
//! solver (a template parameter: no virtual call or option branch per pair). Wall dummies enter with
//! u = u_w, p = p_d (Eq. 9) and the density and sound speed of the EOS of particle a's phase (Eq. 10).
//! Body loads (method.md §5, the exact action-reaction form): a body dummy b receives
//! F_ab = +2 p*_ab V_a V_b grad_a W_ab and the torque ((r_a + r_b)/2 - x_c) x F_ab, accumulated per fluid
//! particle and body in body_force[a * n_bodies + k], body_torque[...] (summed in index order afterwards).
#pragma once

#include <vector>

#include "eos/tait.hpp"
#include "kernels/gaussian.hpp"
#include "neighbors/cell_list.hpp"
#include "particles/particles.hpp"
#include "physics/wall_dummy.hpp"
#include "riemann/face_state.hpp"

namespace sph::physics {

//! `solver` serves fluid-fluid pairs, `wall_solver` fluid-wall pairs (numerics.wall_riemann).
template <int D, class Solver, class WallSolver>
void riemann_sph_rates(const Fluid<D>& f, const Walls<D>& w, const CellList<D>& fluid_cells,
                       const CellList<D>& wall_cells, const std::vector<eos::Tait>& eos,
                       const kernels::Gaussian<D>& W, const Solver& solver, const WallSolver& wall_solver, const Vec<D>& g,
                       std::vector<Real>& drho, std::vector<Vec<D>>& du, const std::vector<Vec<D>>& body_centres,
                       std::vector<Vec<D>>& body_force, std::vector<Real>& body_torque, bool well_balanced) {
  const std::size_t n_bodies = body_centres.size();
  const Real h = W.h();
  const Real r2_max = W.support_radius() * W.support_radius();
  const Real V_w = w.volume;
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < f.n_local; ++a) {
    const Vec<D> x_a = f.x[a];
    const Vec<D> u_a = f.u[a];
    const Real rho_a = f.rho[a], p_a = f.p[a], c_a = f.c[a];
    Real sum_rho = 0.0;
    Vec<D> sum_u = Vec<D>::Zero();
    for (std::size_t k = 0; k < n_bodies; ++k) {
      body_force[static_cast<std::size_t>(a) * n_bodies + k].setZero();
      body_torque[static_cast<std::size_t>(a) * n_bodies + k] = 0.0;
    }
    const Real V_a = f.m[a] / rho_a;
    const long cell_a = fluid_cells.key(a);
    auto pair = [&](const auto& pair_solver, const Vec<D>& r_ab, Real r, Real inv_r, const riemann::FaceState& L, Real V_b) {
      const riemann::FaceState R{rho_a, u_a.dot(r_ab) * inv_r, p_a, c_a};
      // well-balanced u*: p_L - p_R less its hydrostatic part rho~ g . (r_b - r_a) (numerics.well_balanced)
      const Real dp_hydro = well_balanced ? -(2.0 * L.rho * rho_a / (L.rho + rho_a)) * g.dot(r_ab) : 0.0;
      const riemann::StarState s = pair_solver(L, R, riemann::PairGeometry{h, r, dp_hydro});
      const Real F = W.grad_factor(r);  // grad_a W_ab = F r_ab, dW/dr = F r
      sum_rho += (s.u_star - R.u) * F * r * V_b;
      sum_u += (s.p_star * F * V_b) * r_ab;
      return s.p_star * F;
    };
    fluid_cells.visit(cell_a, [&](Index b) {
      if (b == a) return;
      const Vec<D> r_ab = x_a - f.x[b];
      const Real r2 = r_ab.squaredNorm();
      if (r2 >= r2_max || r2 == 0.0) return;
      const Real r = std::sqrt(r2), inv_r = 1.0 / r;
      pair(solver, r_ab, r, inv_r, riemann::FaceState{f.rho[b], f.u[b].dot(r_ab) * inv_r, f.p[b], f.c[b]}, f.m[b] / f.rho[b]);
    });
    if (w.size() > 0) {
      const std::size_t n_phases = eos.size(), k_a = static_cast<std::size_t>(f.phase[a]);
      wall_cells.visit(cell_a, [&](Index b) {
        const Vec<D> r_ab = x_a - w.x[b];
        const Real r2 = r_ab.squaredNorm();
        if (r2 >= r2_max || r2 == 0.0) return;
        const Real r = std::sqrt(r2), inv_r = 1.0 / r;
        const std::size_t i = static_cast<std::size_t>(b) * n_phases + k_a;  // Eq. 10 with the EOS of a's phase
        const Real pF = pair(wall_solver, r_ab, r, inv_r, riemann::FaceState{w.rho_k[i], w.u[b].dot(r_ab) * inv_r, w.p_k[i], w.c_k[i]}, V_w);
        const int k = w.body[b];
        if (k >= 0) {  // reaction on the body: F_ab = 2 p* V_a V_b grad_a W_ab
          const Vec<D> F_ab = (2.0 * pF * V_a * V_w) * r_ab;
          const std::size_t j = static_cast<std::size_t>(a) * n_bodies + static_cast<std::size_t>(k);
          body_force[j] += F_ab;
          if constexpr (D == 2) {
            const Vec<D> lever = 0.5 * (x_a + w.x[b]) - body_centres[static_cast<std::size_t>(k)];
            body_torque[j] += lever[0] * F_ab[1] - lever[1] * F_ab[0];
          }
        }
      });
    }
    drho[a] = -2.0 * rho_a * sum_rho;
    du[a] = g - (2.0 / rho_a) * sum_u;
  }
}

}  // namespace sph::physics
