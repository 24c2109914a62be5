//! \file shifting.hpp
//! \brief Multiphase particle shifting (method.md §7.1-7.2; seed Eqs. 14-15; Mokos et al. 2017,
//! Khayyer, Gotoh, Shimizu 2019), applied once per step after the corrector:
//!   delta r'_a = -A_s h U dt grad C_a  (U = |u|_max of all fluid particles, the seed; or |u_a|),
//!   step 1, heavy phase (air ignored, grad C over water + walls, free_surface.hpp):
//!     splash: 0;  surface and near_surface: (I - n n) delta r'_a;  interior: delta r'_a;
//!   step 2, light phases: delta r'_a with grad C over ALL fluid particles (water at its shifted
//!     positions) + walls, no projection.
//! Each |delta r_a| is capped at max_shift_over_dx * dx [U, method.md §7.1]. The seed mentions no
//! correction of u, rho after the shift; with mass_consistent the water density follows the volume
//! change of the shift, rho_a *= 1 - div(delta r)_a [U] (no Taylor correction of u). Within a step all shifts of a phase are computed
//! from the same positions, then applied (independent of the thread count).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "neighbors/pair_buffer.hpp"
#include "physics/free_surface.hpp"

namespace sph::physics {

struct ShiftingParams {
  Real A_s = 2.0;             //!< seed Eq. 14
  bool local_speed = false;   //!< false: the seed's global |u|_max; true: the local |u_a| (Mokos, DualSPHysics)
  Real max_shift = 0;         //!< cap on |delta r| [m]
  bool mass_consistent = false;  //!< water: rho_a *= 1 - div(delta r)_a after the shift (see shift_particles)
  Real rho0_heavy = 1000;        //!< reference density of the heavy phase [kg/m^3] (volumes of the div sum)
};

//! Shifts the fluid particle positions in place. `surface` holds the classes, normals and grad C of the heavy
//! phase in the current particle order: the time step's come from its corrector's rate sweep, at phi^{n+1/2}
//! (riemann_sph.hpp; detect_free_surface computes the same at the current positions); `shift` is scratch
//! (it may be surface.grad_C). Returns the largest |delta r| applied [m].
template <int D>
Real shift_particles(Fluid<D>& f, const Walls<D>& w, const CellList<D>& fluid_cells, const CellList<D>& wall_cells,
                     const kernels::Gaussian<D>& W, const ShiftingParams& prm, Real dt, const SurfaceField<D>& surface,
                     std::vector<Vec<D>>& shift, std::vector<Vec<D>>& shift_heavy, std::vector<Real>& div_scratch) {
  const Index N = f.n_local;
  Real u2_max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : u2_max)
  for (Index a = 0; a < N; ++a) u2_max = std::max(u2_max, f.u[a].squaredNorm());
  const Real U_max = std::sqrt(u2_max), h = W.h(), r2_max = W.support_radius2(), V_w = w.volume;
  auto scaled = [&](Index a, const Vec<D>& grad_C) {
    const Real U = prm.local_speed ? f.u[a].norm() : U_max;
    Vec<D> d = (-prm.A_s * h * U * dt) * grad_C;
    const Real n = d.norm();
    if (n > prm.max_shift) d *= prm.max_shift / n;
    return d;
  };
  shift.resize(static_cast<std::size_t>(N));
  // step 1: the heavy phase, from the detection's grad C (water + walls); `shift` may be surface.grad_C
  // itself (the simulation turns grad C into the shifts in place): each i reads grad_C[i] before it writes shift[i]
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < N; ++a) {
    const std::size_t i = static_cast<std::size_t>(a);
    const SurfaceClass k = surface.cls[i];
    Vec<D> d = Vec<D>::Zero();
    if (k != SurfaceClass::not_heavy && k != SurfaceClass::splash) {
      d = scaled(a, surface.grad_C[i]);
      if (k == SurfaceClass::surface || k == SurfaceClass::near_surface) d -= surface.normal[i].dot(d) * surface.normal[i];
    }
    shift[i] = d;
  }
  Real moved = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved)
  for (Index a = 0; a < N; ++a) {
    f.x[a] += shift[static_cast<std::size_t>(a)];
    moved = std::max(moved, shift[static_cast<std::size_t>(a)].norm());
  }
  // step 2, one sweep: the light phases' shift (grad C over all fluid particles, water already shifted, and
  // walls) and, with mass_consistent, the water's div(delta r) (below)
  std::vector<Real>& div = div_scratch;
  div.resize(static_cast<std::size_t>(N));  // set for every particle by the sweep
  if (prm.mass_consistent) shift_heavy = shift;  // step 1's shifts (light phases: zero)
  const Real *m_f = f.m.data(), *rho_f = f.rho.data();
  const Real* d_h = shift_heavy.empty() ? nullptr : shift_heavy[0].data();  // packed: component d of b at [D b + d]
#pragma omp parallel
  {
    PairBuffer<D> nb, wb;  // fluid, wall neighbours
#pragma omp for schedule(static)
    for (Index a = 0; a < N; ++a) {
      const std::size_t i = static_cast<std::size_t>(a);
      const Vec<D> x_a = f.x[a];
      div[i] = 0.0;
      if (f.phase[a] == 0) {
        shift[i].setZero();
        if (!prm.mass_consistent) continue;
        // Mass rides on the particles: a shift that spreads water particles (div delta r > 0) must lower
        // their density, or the water's volume sum m/rho drifts from the area its particles cover (study
        // shifting_disorder). Water only, air ignored as in step 1 (applied to air too, it fed back through
        // the air pressure and blew air out of the hydrostatic tank):
        // div(delta r)_a = sum_b V_b (delta r_b - delta r_a) . grad_a W_ab over water (+ walls, delta r = 0),
        // with reference volumes V_b = m_b / rho0 (with m_b / rho_b a particle whose density had fallen
        // weighed more and pulled its neighbours down in turn: a runaway to negative densities).
        const Vec<D> d_a = shift_heavy[i];
        Real div_a = 0.0;
        nb.gather(fluid_cells, f.x, x_a, r2_max, GatherFilter{f.phase.data(), 0, N});
        nb.kernel(W, false);
        const Index* bf = nb.b.data();
        const Real inv_rho0 = 1.0 / prm.rho0_heavy;
#pragma omp simd reduction(+ : div_a)
        for (int k = 0; k < nb.n; ++k) {
          const std::size_t b = static_cast<std::size_t>(bf[k]);
          Real dd = 0.0;
          for (int d = 0; d < D; ++d) dd += (d_h[D * b + static_cast<std::size_t>(d)] - d_a[d]) * nb.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
          div_a += (m_f[b] * inv_rho0) * nb.F[static_cast<std::size_t>(k)] * dd;
        }
        if (w.size() > 0) {
          wb.gather(wall_cells, w.x, x_a, r2_max);
          wb.kernel(W, false);
#pragma omp simd reduction(+ : div_a)
          for (int k = 0; k < wb.n; ++k) {
            Real dd = 0.0;
            for (int d = 0; d < D; ++d) dd += d_a[d] * wb.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
            div_a -= V_w * wb.F[static_cast<std::size_t>(k)] * dd;
          }
        }
        div[i] = div_a;
        continue;
      }
      // light phase: grad C over all fluid particles and the walls
      Real G0 = 0.0, G1 = 0.0, G2 = 0.0;
      auto add = [&](const PairBuffer<D>& buf, auto&& volume) {
        const Real* F = buf.F.data();
        Real g0 = 0.0, g1 = 0.0, g2 = 0.0;  // own accumulators (see free_surface.hpp)
#pragma omp simd reduction(+ : g0, g1, g2)
        for (int k = 0; k < buf.n; ++k) {
          const Real VF = volume(k) * F[k];
          g0 += VF * buf.r_ab[0][static_cast<std::size_t>(k)];
          if constexpr (D >= 2) g1 += VF * buf.r_ab[D >= 2 ? 1 : 0][static_cast<std::size_t>(k)];
          if constexpr (D >= 3) g2 += VF * buf.r_ab[D >= 3 ? 2 : 0][static_cast<std::size_t>(k)];
        }
        G0 += g0, G1 += g1, G2 += g2;
      };
      nb.gather(fluid_cells, f.x, x_a, r2_max);
      nb.kernel(W, false);
      const Index* bf = nb.b.data();
      add(nb, [&](int k) { const std::size_t b = static_cast<std::size_t>(bf[k]); return m_f[b] / rho_f[b]; });
      if (w.size() > 0) {
        wb.gather(wall_cells, w.x, x_a, r2_max);
        wb.kernel(W, false);
        add(wb, [&](int) { return V_w; });
      }
      const Real gs[3] = {G0, G1, G2};
      Vec<D> gC;
      for (int d = 0; d < D; ++d) gC[d] = gs[d];
      shift[i] = scaled(a, gC);
    }
  }
#pragma omp parallel for schedule(static) reduction(max : moved)
  for (Index a = 0; a < N; ++a) {
    f.x[a] += shift[static_cast<std::size_t>(a)];
    moved = std::max(moved, shift[static_cast<std::size_t>(a)].norm());
    if (prm.mass_consistent) f.rho[a] *= 1.0 - div[static_cast<std::size_t>(a)];
  }
  return moved;
}

}  // namespace sph::physics
