//! \file riemann_sph.hpp
//! \brief The Riemann-SPH rates, paper Eq. 3 (method.md §1.1), in one gather sweep over fluid and wall neighbours:
//!   Drho_a/Dt = -2 rho_a sum_b (u*_ab - u_R) (dW/dr) V_b,   Du_a/Dt = g - (2/rho_a) sum_b p*_ab grad_a W_ab V_b,
//! L = b, R = a (face_state.hpp); (u*, p*) from the pairwise solver, a template parameter (no virtual call per pair).
//! Wall dummies: u_w, p_d (Eq. 9), the EOS of a's phase (Eq. 10). Body loads (method.md §5, action-reaction): dummy b
//! receives F_ab = +2 p*_ab V_a V_b grad_a W_ab and the torque ((r_a + r_b)/2 - x_c) x F_ab, summed in index order.
#pragma once

#include <cmath>
#include <type_traits>
#include <vector>

#include "bodies/rigid_body.hpp"
#include "eos/tait.hpp"
#include "kernels/gaussian.hpp"
#include "neighbors/cell_list.hpp"
#include "neighbors/pair_buffer.hpp"
#include "particles/particles.hpp"
#include "physics/free_surface.hpp"
#include "physics/wall_dummy.hpp"
#include "riemann/face_state.hpp"

namespace sph::physics {

//! Per-particle factors of the pairs, formed once per evaluation instead of once per pair: V = m/rho and
//! sqrt(rho) of the fluid particles, sqrt(rho_k) of the wall dummies (layout of w.rho_k).
struct RateScratch {
  std::vector<Real> V, sqrt_rho, sqrt_rho_w;
};

//! The divergence of the heavy phase's shifts (mass-consistent density after the shift, shifting.hpp), formed by
//! the corrector's sweep from the neighbours it has gathered: for a heavy-phase (phase 0) particle a,
//!   div(delta r)_a = sum_b V_b (delta r_b - delta r_a) . grad_a W_ab over heavy-phase fluid neighbours (+ walls,
//!   delta r = 0), V_b = m_b / rho0 (reference volumes: with m_b / rho_b the densities run away to negative values);
//!   light phases: 0 (a shift that spreads water particles must lower their density, or the water's volume sum m/rho
//!   drifts from the area it covers; applied to the air, the correction blows it out of the tank: docs/method/choices.md).
//! The pairs are those of this evaluation (phi^{n+1/2}), half a step before the shift is applied.
struct ShiftDivergence {
  const Real* dr = nullptr;  //!< the heavy shifts, packed: component d of b at [D b + d] (light phases: 0) [m]
  Real inv_rho0 = 1e-3;      //!< 1 / reference density of the heavy phase [m^3/kg]
  Real* div = nullptr;       //!< out: div(delta r) per owned particle [-]
};

//! sum_b heavy(b) V_b (delta r_b - delta r_a) . F_k r_ab over the fluid pairs of `nb` (V_b = m_b inv_rho0).
//! `heavy` should capture by value (see add_surface_sums).
template <int D, class Heavy>
Real shift_divergence(const PairBuffer<D>& nb, const ShiftDivergence& sd, const Real* m_f, const Vec<D>& dr_a, Heavy&& heavy) {
  const Index* bf = nb.b.data();
  const Real* F = nb.F.data();
  const Real* dr = sd.dr;
  Real div = 0.0;
#pragma omp simd reduction(+ : div)
  for (int k = 0; k < nb.n; ++k) {
    const std::size_t b = static_cast<std::size_t>(bf[k]);
    Real dd = 0.0;
    for (int d = 0; d < D; ++d) dd += (dr[D * b + static_cast<std::size_t>(d)] - dr_a[d]) * nb.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
    div += heavy(k) * m_f[b] * F[k] * dd;
  }
  return div * sd.inv_rho0;
}

//! `solver` serves fluid-fluid pairs, `wall_solver` fluid-wall pairs (numerics.wall_riemann). numerics.u_star_dp:
//! `well_balanced` removes rho~ g . (r_b - r_a) from p_L - p_R in u* ("hydrostatic"); `grad_p` (the renormalised
//! gradient of every fluid particle, pressure_gradient.hpp, or nullptr) removes (grad_p_a + grad_p_b)/2 . (r_b - r_a)
//! in fluid pairs and grad_p_a . (r_b - r_a) in wall pairs ("renormalised": the dummies have no gradient).
//! `dp_dissipative` (numerics.u_star_dp_limit = "dissipative"): that term only where it dissipates (face_state.hpp).
//! With `detect` (the step's first evaluation, at phi^n, when shifting is on) the sweep also classifies the heavy
//! phase into `surface` (free_surface.hpp) from the neighbours it has gathered: grad C and M over the heavy-phase
//! fluid neighbours and the walls, at the positions of this evaluation; mark_near_surface is the caller's (it needs every class first).
//! With `shift_div` the sweep also forms div(delta r) (ShiftDivergence above).
template <int D, class Solver, class WallSolver>
void riemann_sph_rates(const Fluid<D>& f, const Walls<D>& w, const CellList<D>& fluid_cells,
                       const CellList<D>& wall_cells, const std::vector<eos::Tait>& eos,
                       const kernels::Gaussian<D>& W, const Solver& solver, const WallSolver& wall_solver, const Vec<D>& g,
                       std::vector<Real>& drho, std::vector<Vec<D>>& du, const std::vector<Vec<D>>& body_centres,
                       std::vector<Vec<D>>& body_force, std::vector<Angular<D>>& body_torque, bool well_balanced,
                       bool dp_dissipative, const Vec<D>* grad_p, RateScratch& scratch, const FreeSurfaceParams* detect = nullptr,
                       SurfaceField<D>* surface = nullptr, const ShiftDivergence* shift_div = nullptr) {
  const std::size_t n_bodies = body_centres.size();
  const Real h = W.h();
  const Real r2_max = W.support_radius2();
  const Real V_w = w.volume;
  const Real wb = well_balanced ? 1.0 : 0.0;
  const Real dis = dp_dissipative ? 1.0 : 0.0;  // numerics.u_star_dp_limit = "dissipative" (riemann/face_state.hpp)
  const std::size_t n_phases = eos.size();
  const Real* u_f = f.u.empty() ? nullptr : f.u[0].data();  // Vec<D> packed: component d of b at [D b + d]
  const Real* u_w = w.u.empty() ? nullptr : w.u[0].data();
  const Real *rho_f = f.rho.data(), *p_f = f.p.data(), *c_f = f.c.data(), *m_f = f.m.data();
  const Real *rho_w = w.rho_k.data(), *p_w = w.p_k.data(), *c_w = w.c_k.data();
  const Index n_all = static_cast<Index>(f.x.size());
  scratch.V.resize(f.x.size());
  scratch.sqrt_rho.resize(f.x.size());
  scratch.sqrt_rho_w.resize(w.rho_k.size());
  Real *V_f = scratch.V.data(), *sr_f = scratch.sqrt_rho.data(), *sr_w = scratch.sqrt_rho_w.data();
  const Index n_wk = static_cast<Index>(w.rho_k.size());
  const int* phase_f = f.phase.data();
  if (detect != nullptr) resize_surface(f, *surface);
#pragma omp parallel
  {
#pragma omp for schedule(static) nowait
    for (Index b = 0; b < n_all; ++b) {
      V_f[b] = m_f[b] / rho_f[b];
      sr_f[b] = std::sqrt(rho_f[b]);
    }
#pragma omp for schedule(static)
    for (Index i = 0; i < n_wk; ++i) sr_w[i] = std::sqrt(rho_w[i]);
  }
#pragma omp parallel
  {
    PairBuffer<D> nb, wn;  // fluid, wall neighbours (nb is kept for the umbrella scan of the detection)
#pragma omp for schedule(static)
    for (Index a = 0; a < f.n_local; ++a) {
      const Vec<D> x_a = f.x[a];
      const Vec<D> u_a = f.u[a];
      const Real rho_a = f.rho[a], p_a = f.p[a], c_a = f.c[a], sqrt_rho_a = sr_f[a];
      const Vec<D> gp_a = grad_p != nullptr ? grad_p[a] : Vec<D>::Zero();
      Real s_rho = 0.0, s_u0 = 0.0, s_u1 = 0.0, s_u2 = 0.0;
      // one pair (L = b, R = a): its continuity term (u* - u_R) F r V_b and p* F; the loops below add them
      // to the reduction variables of their own scope
      struct Terms {
        Real rho, pF;
      };
      auto pair = [&](const PairBuffer<D>& buf, const auto& pair_solver, int k, const riemann::FaceState& L, Real sqrt_rho_L,
                      Real u_R, Real V_b, Real dp_lin) {
        const std::size_t kk = static_cast<std::size_t>(k);
        const Real r = buf.r[kk], F = buf.F[kk], inv_r = buf.inv_r[kk];
        const riemann::FaceState R{rho_a, u_R, p_a, c_a};
        Real g_r = 0.0;
        for (int d = 0; d < D; ++d) g_r += g[d] * buf.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
        // well-balanced u*: the solver removes rho~ g . (r_b - r_a) from p_L - p_R (numerics.u_star_dp = "hydrostatic")
        const riemann::StarState st =
            star(pair_solver, L, R, riemann::PairGeometry::with_inv_r(h, r, inv_r, -wb * g_r, dp_lin, dis), sqrt_rho_L, sqrt_rho_a);
        return Terms{(st.u_star - R.u) * F * r * V_b, st.p_star * F};
      };
      // u . e_ab of velocity u (packed, index j) along pair k
      auto normal_speed = [&](const PairBuffer<D>& buf, const Real* u, std::size_t j, int k) {
        Real s = 0.0;
        for (int d = 0; d < D; ++d) s += u[D * j + static_cast<std::size_t>(d)] * buf.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
        return s * buf.inv_r[static_cast<std::size_t>(k)];
      };
      auto own_speed = [&](const PairBuffer<D>& buf, int k) {
        Real s = 0.0;
        for (int d = 0; d < D; ++d) s += u_a[d] * buf.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
        return s * buf.inv_r[static_cast<std::size_t>(k)];
      };
      nb.gather(fluid_cells, f.x, x_a, r2_max);
      nb.kernel(W, true);
      const int n_f = nb.n;
      const Index* bf = nb.b.data();
      const Real *rx = nb.r_ab[0].data(), *ry = nb.r_ab[D >= 2 ? 1 : 0].data(), *rz = nb.r_ab[D >= 3 ? 2 : 0].data();
      // the fluid pairs; `renormalised` is a compile-time choice (no per-pair test of the option)
      Real* V_k = nb.s.data();
      auto fluid_pairs = [&](auto renormalised) {
        Real f_rho = 0.0, f_u0 = 0.0, f_u1 = 0.0, f_u2 = 0.0;
#pragma omp simd reduction(+ : f_rho, f_u0, f_u1, f_u2)
        for (int k = 0; k < n_f; ++k) {
          const std::size_t b = static_cast<std::size_t>(bf[k]);
          const Real V_b = V_f[b];
          V_k[k] = V_b;  // for the detection's sums below (a contiguous copy: no second gather)
          Real dp_lin = 0.0;  // (grad_p_a + grad_p_b)/2 . (r_b - r_a) = -(...)/2 . r_ab
          if constexpr (decltype(renormalised)::value) {
            const Real* gp_b = grad_p[b].data();
            for (int d = 0; d < D; ++d)
              dp_lin -= 0.5 * (gp_a[d] + gp_b[d]) * nb.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
          }
          const Terms t = pair(nb, solver, k, riemann::FaceState{rho_f[b], normal_speed(nb, u_f, b, k), p_f[b], c_f[b]}, sr_f[b],
                               own_speed(nb, k), V_b, dp_lin);
          f_rho += t.rho;
          f_u0 += t.pF * V_b * rx[k];
          if constexpr (D >= 2) f_u1 += t.pF * V_b * ry[k];
          if constexpr (D >= 3) f_u2 += t.pF * V_b * rz[k];
        }
        s_rho += f_rho;
        s_u0 += f_u0;
        s_u1 += f_u1;
        s_u2 += f_u2;
      };
      if (grad_p != nullptr)
        fluid_pairs(std::true_type{});
      else
        fluid_pairs(std::false_type{});
      // the detection's sums over the heavy-phase fluid neighbours (a loop of its own: the pair loop keeps its registers)
      const bool classify = D >= 2 && detect != nullptr && f.phase[a] == 0;  // (no detection in 1D: case_spec refuses it)
      SurfaceSums S;
      if (classify && n_phases == 1)
        add_surface_sums(nb, [V_k](int k) { return V_k[k]; }, S);
      else if (classify)
        add_surface_sums(nb, [V_k, phase_f, bf](int k) { return phase_f[bf[k]] == 0 ? V_k[k] : Real(0); }, S);
      const bool diverge = shift_div != nullptr && f.phase[a] == 0;
      Vec<D> dr_a = Vec<D>::Zero();
      Real div_dr = 0.0;
      if (diverge) {
        for (int d = 0; d < D; ++d) dr_a[d] = shift_div->dr[D * static_cast<std::size_t>(a) + static_cast<std::size_t>(d)];
        if (n_phases == 1)
          div_dr = shift_divergence(nb, *shift_div, m_f, dr_a, [](int) { return Real(1); });
        else
          div_dr = shift_divergence(nb, *shift_div, m_f, dr_a, [phase_f, bf](int k) { return phase_f[bf[k]] == 0 ? Real(1) : Real(0); });
      }
      for (std::size_t j = static_cast<std::size_t>(a) * n_bodies, e = j + n_bodies; j < e; ++j) {
        body_force[j].setZero();
        body_torque[j] = angular_zero<D>();
      }
      if (w.size() > 0) {
        const std::size_t k_a = static_cast<std::size_t>(f.phase[a]);
        wn.gather(wall_cells, w.x, x_a, r2_max);
        wn.kernel(W, true);
        const int n_w = wn.n;
        const Index* bw = wn.b.data();
        Real* pF_w = wn.s.data();
        const Real *wx = wn.r_ab[0].data(), *wy = wn.r_ab[D >= 2 ? 1 : 0].data(), *wz = wn.r_ab[D >= 3 ? 2 : 0].data();
#pragma omp simd reduction(+ : s_rho, s_u0, s_u1, s_u2)
        for (int k = 0; k < n_w; ++k) {
          const std::size_t b = static_cast<std::size_t>(bw[k]);
          const std::size_t i = b * n_phases + k_a;  // Eq. 10 with the EOS of a's phase
          Real dp_lin = 0.0;  // grad_p_a . (r_b - r_a) (0 unless renormalised)
          for (int d = 0; d < D; ++d) dp_lin -= gp_a[d] * wn.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
          const Terms t = pair(wn, wall_solver, k, riemann::FaceState{rho_w[i], normal_speed(wn, u_w, b, k), p_w[i], c_w[i]}, sr_w[i],
                               own_speed(wn, k), V_w, dp_lin);
          pF_w[k] = t.pF;
          s_rho += t.rho;
          s_u0 += t.pF * V_w * wx[k];
          if constexpr (D >= 2) s_u1 += t.pF * V_w * wy[k];
          if constexpr (D >= 3) s_u2 += t.pF * V_w * wz[k];
        }
        if (n_bodies > 0) {
          const Real V_a = f.m[a] / rho_a;
          for (int k = 0; k < n_w; ++k) {
            const Index b = bw[k];
            const int kb = w.body[b];
            if (kb < 0) continue;
            // reaction on the body: F_ab = 2 p* V_a V_b grad_a W_ab
            const Vec<D> F_ab = (2.0 * pF_w[k] * V_a * V_w) * wn.rvec(k);
            const std::size_t j = static_cast<std::size_t>(a) * n_bodies + static_cast<std::size_t>(kb);
            body_force[j] += F_ab;
            if constexpr (D >= 2) {
              const Vec<D> lever = 0.5 * (x_a + w.x[b]) - body_centres[static_cast<std::size_t>(kb)];
              body_torque[j] += moment<D>(lever, F_ab);
            }
          }
        }
      }
      if (classify && w.size() > 0) add_surface_sums(wn, [V_w](int) { return V_w; }, S);
      if (diverge) {  // the walls' shifts are 0: - sum_w V_w delta r_a . grad_a W_aw
        Real dw = 0.0;
        const Real* F_w = wn.F.data();
        const int n_w = w.size() > 0 ? wn.n : 0;
#pragma omp simd reduction(+ : dw)
        for (int k = 0; k < n_w; ++k) {
          Real dd = 0.0;
          for (int d = 0; d < D; ++d) dd += dr_a[d] * wn.r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
          dw += F_w[k] * dd;
        }
        shift_div->div[a] = div_dr - V_w * dw;
      } else if (shift_div != nullptr) {
        shift_div->div[a] = 0.0;
      }
      if constexpr (D >= 2) {
        if (classify)
          classify_particle(static_cast<std::size_t>(a), S, nb, [&](int k) { return phase_f[bf[k]] == 0; }, *detect, h, *surface);
        else if (detect != nullptr)
          clear_surface(static_cast<std::size_t>(a), *surface);
      }
      drho[a] = -2.0 * rho_a * s_rho;
      Vec<D> s_u;
      s_u[0] = s_u0;
      if constexpr (D >= 2) s_u[1] = s_u1;
      if constexpr (D >= 3) s_u[2] = s_u2;
      du[a] = g - (2.0 / rho_a) * s_u;
    }
  }
}

}  // namespace sph::physics
