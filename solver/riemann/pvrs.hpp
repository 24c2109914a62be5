//! \file pvrs.hpp
//! \brief "pvrs": impedance-weighted linearised (acoustic) Riemann solver, paper Eq. 4 (method.md §1.2;
//! Toro 2009 §9.3):
//!   u* = (Z_L u_L + Z_R u_R + (p_L - p_R)) / (Z_L + Z_R),
//!   p* = (Z_R p_L + Z_L p_R + Z_L Z_R (u_L - u_R)) / (Z_L + Z_R),   Z_K = rho_K c_K.
#pragma once

#include "riemann/face_state.hpp"

namespace sph::riemann {

//! Eq. 4 star velocity (shared by pvrs and pvrs_limited: the paper limits p* only).
inline Real pvrs_u_star(const FaceState& L, const FaceState& R, Real z_L, Real z_R, Real dp_hydro = 0, Real dissipative = 0) {
  return (z_L * L.u + z_R * R.u + u_star_dp_term(L.p - R.p, dp_hydro, dissipative)) / (z_L + z_R);
}

struct Pvrs {
  static constexpr const char* kName = "pvrs";
  StarState operator()(const FaceState& L, const FaceState& R, const PairGeometry& g) const {
    const Real z_L = L.rho * L.c;
    const Real z_R = R.rho * R.c;
    const Real dp_hydro = 2.0 * L.rho * R.rho / (L.rho + R.rho) * g.g_dr + g.dp_lin;  // rho~ g . (r_b - r_a), or the linear part
    const Real u_star = pvrs_u_star(L, R, z_L, z_R, dp_hydro, g.dissipative);
    const Real p_star = (z_R * L.p + z_L * R.p + z_L * z_R * (L.u - R.u)) / (z_L + z_R);
    return {u_star, p_star};
  }
};

}  // namespace sph::riemann
