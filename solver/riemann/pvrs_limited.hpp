//! \file pvrs_limited.hpp
//! \brief "pvrs_limited" (the paper's scheme): PVRS with the dissipation limiter, paper Eq. 5 / appendix Eq. 22 (method.md §1.3):
//!   p* = (Z_R p_L + Z_L p_R + phi Z_L Z_R (u_L - u_R)) / (Z_L + Z_R),   phi = min{ lambda max[rho~ (u_L - u_R), 0], c_RL / D },
//!   lambda = alpha h (c_a + c_b) / (2 D (u_L - u_R) r),  D = 2 Z_L Z_R/(Z_L + Z_R),  rho~ = 2 rho_L rho_R / (rho_L + rho_R),
//!   c_RL = (c_R rho_R sqrt(rho_R) + c_L rho_L sqrt(rho_L)) / (sqrt(rho_L) + sqrt(rho_R)). lambda is never formed (0/0 at
//!   u_L = u_R): phi = alpha h (c_a + c_b) rho~ / (2 D r) in compression, 0 in expansion. u* is Eq. 4's (face_state.hpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "riemann/pvrs.hpp"

namespace sph::riemann {

//! Eq. 5 limiter phi (dimensionless) for the pair (L = b, R = a).
inline Real limiter_phi(const FaceState& L, const FaceState& R, Real z_L, Real z_R, const PairGeometry& g,
                        Real alpha) {
  if (!(L.u > R.u)) return 0.0;  // expansion or no relative motion: no dissipation
  const Real D = 2.0 * z_L * z_R / (z_L + z_R);
  const Real rho_tilde = 2.0 * L.rho * R.rho / (L.rho + R.rho);
  const Real sqrt_rho_L = std::sqrt(L.rho);
  const Real sqrt_rho_R = std::sqrt(R.rho);
  const Real c_RL = (R.c * R.rho * sqrt_rho_R + L.c * L.rho * sqrt_rho_L) / (sqrt_rho_L + sqrt_rho_R);
  const Real phi = alpha * g.h * (R.c + L.c) * rho_tilde / (2.0 * D * g.r);
  return std::min(phi, c_RL / D);
}

//! The solver evaluates Eq. 5 in an equivalent form with fewer divisions (the hot loop calls it per pair):
//! phi Z_L Z_R/(Z_L + Z_R) = phi D/2 = min(alpha h (c_a + c_b) rho~ / (4 r), c_RL / 2) in compression, so
//! p* = (Z_R p_L + Z_L p_R)/(Z_L + Z_R) + (u_L - u_R) min(alpha h (c_a + c_b) rho~ / (4 r), c_RL/2), 0 in expansion.
//! test_riemann checks it against limiter_phi (the literal Eq. 5) to round-off.
struct PvrsLimited {
  static constexpr const char* kName = "pvrs_limited";
  //! alpha of Eq. 5 (paper: 0.03), from numerics.limiter_alpha.
  Real alpha;
  StarState operator()(const FaceState& L, const FaceState& R, const PairGeometry& g) const {
    return solve(L, R, g, std::sqrt(L.rho), std::sqrt(R.rho));
  }
  //! The same with sqrt(rho_L), sqrt(rho_R) given, and one division for the three denominators
  //! d_z = Z_L + Z_R, d_rho = rho_L + rho_R, d_s = sqrt(rho_L) + sqrt(rho_R): P = 1/(d_z d_rho d_s),
  //! 1/d_z = P d_rho d_s and so on (divisions bound the vectorised pair loop; the product stays far from
  //! overflow: about 1e13 for water).
  StarState solve(const FaceState& L, const FaceState& R, const PairGeometry& g, Real sqrt_rho_L, Real sqrt_rho_R) const {
    const Real z_L = L.rho * L.c;
    const Real z_R = R.rho * R.c;
    const Real d_z = z_L + z_R, d_rho = L.rho + R.rho, d_s = sqrt_rho_L + sqrt_rho_R;
    const Real P = 1.0 / (d_z * d_rho * d_s);
    const Real inv_z = P * (d_rho * d_s);
    const Real du = L.u - R.u;
    const Real rho_tilde = 2.0 * L.rho * R.rho * (P * (d_z * d_s));
    const Real u_star = (z_L * L.u + z_R * R.u + u_star_dp_term(L.p - R.p, rho_tilde * g.g_dr + g.dp_lin, g.dissipative)) * inv_z;
    // branch-free (the pair loops vectorise): in expansion max(du, 0) = 0 adds exactly nothing
    const Real half_c_RL = 0.5 * (R.c * R.rho * sqrt_rho_R + L.c * L.rho * sqrt_rho_L) * (P * (d_z * d_rho));
    const Real p_star = (z_R * L.p + z_L * R.p) * inv_z +
                        std::max(du, 0.0) * std::min(0.25 * alpha * g.h * (R.c + L.c) * rho_tilde * g.inv_r, half_c_RL);
    return {u_star, p_star};
  }
};

inline StarState star(const PvrsLimited& solver, const FaceState& L, const FaceState& R, const PairGeometry& g,
                      Real sqrt_rho_L, Real sqrt_rho_R) {
  return solver.solve(L, R, g, sqrt_rho_L, sqrt_rho_R);
}

}  // namespace sph::riemann
