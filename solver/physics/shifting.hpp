//! \file shifting.hpp
//! \brief Multiphase particle shifting (method.md §7.1-7.2; seed Eqs. 14-15; Mokos et al. 2017; Khayyer, Gotoh, Shimizu
//! 2019), once per step after the corrector: delta r'_a = -A_s h U dt grad C_a, U = |u^n_a| or the seed's |u^n|_max.
//! Heavy phase (grad C over water + walls; classes and normals of the first rate sweep, free_surface.hpp): splash 0,
//! surface and near_surface (I - n n) delta r'_a, interior delta r'_a; light phases: grad C over all fluid (water
//! shifted) + walls, U from u^{n+1}. Cap max_shift_over_dx * dx [U]; mass_consistent: rho_a *= 1 - div(delta r)_a [U].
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
  bool mass_consistent = false;  //!< water: rho_a *= 1 - div(delta r)_a after the shift (riemann_sph.hpp forms it)
  Real rho0_heavy = 1000;        //!< reference density of the heavy phase [kg/m^3] (volumes of the div sum)
};

//! The largest |u_a| of the fluid particles [m/s] (U of seed Eq. 14).
template <int D>
Real max_speed(const Fluid<D>& f) {
  Real u2_max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : u2_max)
  for (Index a = 0; a < f.n_local; ++a) u2_max = std::max(u2_max, f.u[a].squaredNorm());
  return std::sqrt(u2_max);
}

//! -A_s h U dt grad C capped at prm.max_shift (U: U_max, or |u_a| with local_speed).
template <int D>
Vec<D> scaled_shift(const ShiftingParams& prm, Real h, Real U_max, Real dt, const Vec<D>& u_a, const Vec<D>& grad_C) {
  const Real U = prm.local_speed ? u_a.norm() : U_max;
  Vec<D> d = (-prm.A_s * h * U * dt) * grad_C;
  const Real n = d.norm();
  if (n > prm.max_shift) d *= prm.max_shift / n;
  return d;
}

//! Step 1: the heavy phase's shifts from the classes, normals and grad C of `surface` (current particle order)
//! and the current velocities (those of the classification), written to `shift` for every fluid particle (light
//! phases: 0). `shift` may be surface.grad_C itself (the simulation turns grad C into the shifts in place: each
//! i reads grad_C[i] before it writes shift[i]).
template <int D>
void heavy_shifts(const Fluid<D>& f, const ShiftingParams& prm, Real h, Real dt, const SurfaceField<D>& surface,
                  std::vector<Vec<D>>& shift) {
  const Index N = f.n_local;
  const Real U_max = max_speed(f);
  shift.resize(f.x.size());  // a halo (none yet) keeps zero shifts
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < N; ++a) {
    const std::size_t i = static_cast<std::size_t>(a);
    const SurfaceClass k = surface.cls[i];
    Vec<D> d = Vec<D>::Zero();
    if (k != SurfaceClass::not_heavy && k != SurfaceClass::splash) {
      d = scaled_shift<D>(prm, h, U_max, dt, f.u[a], surface.grad_C[i]);
      if (k == SurfaceClass::surface || k == SurfaceClass::near_surface) d -= surface.normal[i].dot(d) * surface.normal[i];
    }
    shift[i] = d;
  }
  for (std::size_t i = static_cast<std::size_t>(N); i < shift.size(); ++i) shift[i].setZero();
}

//! Moves the fluid particles: the heavy shifts `shift` of step 1 (and, with mass_consistent, rho_a *= 1 - div_shift_a,
//! the divergence of those shifts from the corrector's sweep: 0 for light phases), then step 2 for the light
//! phases (grad C at the shifted water, U from the current velocities, in a sweep over the light particles
//! only; none without them); `shift` is then the light phases' scratch. The cell lists of the step must still be
//! valid (particles moved less than their skin).
//! Returns the largest |delta r| applied [m].
template <int D>
Real shift_particles(Fluid<D>& f, const Walls<D>& w, const CellList<D>& fluid_cells, const CellList<D>& wall_cells,
                     const kernels::Gaussian<D>& W, const ShiftingParams& prm, Real dt, std::vector<Vec<D>>& shift,
                     const std::vector<Real>& div_shift) {
  const Index N = f.n_local;
  const Real h = W.h(), r2_max = W.support_radius2(), V_w = w.volume;
  Real moved = 0.0;
  bool light = false;
#pragma omp parallel for schedule(static) reduction(max : moved) reduction(|| : light)
  for (Index a = 0; a < N; ++a) {
    const std::size_t i = static_cast<std::size_t>(a);
    f.x[a] += shift[i];
    moved = std::max(moved, shift[i].norm());
    if (prm.mass_consistent) f.rho[a] *= 1.0 - div_shift[i];
    light = light || f.phase[a] != 0;
  }
  if (!light) return moved;
  const Real U_max = max_speed(f);
  // step 2: the light phases' shift, grad C over all fluid particles (water already shifted) and walls
  const Real *m_f = f.m.data(), *rho_f = f.rho.data();
#pragma omp parallel
  {
    PairBuffer<D> nb, wb;  // fluid, wall neighbours
#pragma omp for schedule(static)
    for (Index a = 0; a < N; ++a) {
      const std::size_t i = static_cast<std::size_t>(a);
      if (f.phase[a] == 0) {
        shift[i].setZero();
        continue;
      }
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
      const Vec<D> x_a = f.x[a];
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
      shift[i] = scaled_shift<D>(prm, h, U_max, dt, f.u[a], gC);
    }
  }
  // applied once every light shift is formed from the same positions: independent of the thread count
#pragma omp parallel for schedule(static) reduction(max : moved)
  for (Index a = 0; a < N; ++a) {
    f.x[a] += shift[static_cast<std::size_t>(a)];
    moved = std::max(moved, shift[static_cast<std::size_t>(a)].norm());
  }
  return moved;
}

}  // namespace sph::physics
