//! \file pressure_gradient.hpp
//! \brief The renormalised pressure gradient of every fluid particle, for numerics.u_star_dp = "renormalised"
//! (docs/method/choices.md), over the fluid of all phases and the wall dummies (their volume dx^D, Eq. 9's p_k):
//!   <grad p>_a = B_a^-1 sum_b (p_b - p_a) grad_a W_ab V_b,   B_a = -sum_b V_b r_ab (x) grad_a W_ab
//! (Randles & Libersky 1996; Bonet & Lok 1999): exact for a linear p while B_a is invertible; rho_a g where det B_a <=
//! kMinDetB [U]. u* removes (<grad p>_a + <grad p>_b)/2 . (r_b - r_a) from p_L - p_R (Antuono et al. 2012; Eq. 4).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "kernels/gaussian.hpp"
#include "neighbors/cell_list.hpp"
#include "neighbors/pair_buffer.hpp"
#include "particles/particles.hpp"

namespace sph::physics {

//! det B_a at or below this: the hydrostatic rho_a g replaces the renormalised gradient [U]. det B is 1 in the
//! bulk (0.998 on the regular 2D lattice, h = 1.2 dx), 0.37 in the outer row of a flat free surface (0.27-0.44
//! jittered by +-0.2 dx, test_pressure_gradient), 0.09-0.12 in the corner particle of a square block and less in a splash. A free surface
//! must be renormalised (that is where Eq. 4's term is inconsistent); with 0 a dam-break splash particle got a
//! gradient large enough to blow the run up (u = 53 m/s at t = 0.46 s; 2669fda, 2026-12-13).
inline constexpr Real kMinDetB = 0.2;

//! grad_p[a] for a < f.n_local [Pa/m]; V[b] = m_b / rho_b of every fluid particle (the rate sweep's scratch);
//! w.p_k as wall_dummy_pressure left it (n_phases values per dummy).
template <int D>
void renormalised_pressure_gradient(const Fluid<D>& f, const CellList<D>& fluid_cells, const Walls<D>& w,
                                    const CellList<D>& wall_cells, int n_phases, const kernels::Gaussian<D>& W,
                                    const Vec<D>& g, const std::vector<Real>& V, std::vector<Vec<D>>& grad_p) {
  grad_p.resize(f.x.size());
  const Real r2_max = W.support_radius2();
  const Real *p_f = f.p.data(), *V_f = V.data();
  const Real V_w = w.volume;
#pragma omp parallel
  {
    PairBuffer<D> nb;
#pragma omp for schedule(static)
    for (Index a = 0; a < f.n_local; ++a) {
      const Real p_a = p_f[a];
      Real b00 = 0, b01 = 0, b02 = 0, b11 = 0, b12 = 0, b22 = 0, g0 = 0, g1 = 0, g2 = 0;
      // the symmetric B and G as scalars (the loop vectorises); unused components stay 0; `volume` captures by
      // value (see add_surface_sums) and is a type of its own per neighbour set: no per-pair test
      auto sweep = [&](const Real* p_b, auto&& volume, std::size_t stride, std::size_t off) {
        const Index* bf = nb.b.data();
        const Real *F = nb.F.data(), *rx = nb.r_ab[0].data(), *ry = nb.r_ab[D >= 2 ? 1 : 0].data(),
                   *rz = nb.r_ab[D >= 3 ? 2 : 0].data();
#pragma omp simd reduction(+ : b00, b01, b02, b11, b12, b22, g0, g1, g2)
        for (int k = 0; k < nb.n; ++k) {
          const std::size_t b = static_cast<std::size_t>(bf[k]);
          const Real FV = F[k] * volume(b), dpFV = (p_b[b * stride + off] - p_a) * FV;
          b00 -= FV * rx[k] * rx[k];
          g0 += dpFV * rx[k];
          if constexpr (D >= 2) {
            b01 -= FV * rx[k] * ry[k];
            b11 -= FV * ry[k] * ry[k];
            g1 += dpFV * ry[k];
          }
          if constexpr (D >= 3) {
            b02 -= FV * rx[k] * rz[k];
            b12 -= FV * ry[k] * rz[k];
            b22 -= FV * rz[k] * rz[k];
            g2 += dpFV * rz[k];
          }
        }
      };
      nb.gather(fluid_cells, f.x, f.x[a], r2_max);
      nb.kernel(W, false);
      sweep(p_f, [V_f](std::size_t b) { return V_f[b]; }, 1, 0);
      if (w.size() > 0) {
        nb.gather(wall_cells, w.x, f.x[a], r2_max);
        nb.kernel(W, false);
        sweep(w.p_k.data(), [V_w](std::size_t) { return V_w; }, static_cast<std::size_t>(n_phases), static_cast<std::size_t>(f.phase[a]));
      }
      const Real bs[3][3] = {{b00, b01, b02}, {b01, b11, b12}, {b02, b12, b22}}, gs[3] = {g0, g1, g2};
      Mat<D> B;
      Vec<D> G;
      for (int i = 0; i < D; ++i) {
        G[i] = gs[i];
        for (int j = 0; j < D; ++j) B(i, j) = bs[i][j];
      }
      const Real det = B.determinant();
      grad_p[static_cast<std::size_t>(a)] = det > kMinDetB ? Vec<D>(B.inverse() * G) : Vec<D>(f.rho[a] * g);
    }
  }
}

}  // namespace sph::physics
