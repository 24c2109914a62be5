//! \file face_state.hpp
//! \brief The common signature of every pairwise Riemann solver (method.md §1.2):
//!   StarState solve(const FaceState& L, const FaceState& R, const PairGeometry& g).
//! L is neighbour b, R is particle a; u_L = u_b . e_ab, u_R = u_a . e_ab with e_ab = (r_a - r_b)/|r_ab|,
//! so u_L > u_R means the pair approaches (compression).
#pragma once

#include "core/types.hpp"

namespace sph::riemann {

//! One side of the pair problem: density [kg/m^3], normal velocity [m/s], pressure [Pa], sound speed [m/s].
struct FaceState {
  Real rho;
  Real u;
  Real p;
  Real c;
};

//! Pair geometry used by the dissipation limiter: smoothing length h, distance r = |r_a - r_b| [m] and
//! inv_r = 1/r [1/m] (the pair loop has both); and what the pressure-based solvers remove from p_L - p_R in
//! Eq. 4's u* (numerics.u_star_dp; both 0: the paper's Eq. 4): rho~ g_dr with g_dr = g . (r_b - r_a) [m^2/s^2]
//! ("hydrostatic"; rho~ = 2 rho_L rho_R / (rho_L + rho_R), which pvrs_limited forms anyway) and dp_lin [Pa]
//! ("renormalised": the linear part (<grad p>_a + <grad p>_b)/2 . (r_b - r_a)).
//! `dissipative` (1 or 0, numerics.u_star_dp_limit): whether u_star_dp_term keeps the term only where it dissipates.
struct PairGeometry {
  Real h;
  Real r;
  Real inv_r;
  Real g_dr;
  Real dp_lin = 0;
  Real dissipative = 0;
  PairGeometry(Real h_, Real r_, Real g_dr_ = 0) : h(h_), r(r_), inv_r(1.0 / r_), g_dr(g_dr_) {}
  //! With 1/r already at hand (the pair loop): no division.
  static PairGeometry with_inv_r(Real h_, Real r_, Real inv_r_, Real g_dr_, Real dp_lin_ = 0, Real dissipative_ = 0) {
    return {h_, r_, inv_r_, g_dr_, dp_lin_, dissipative_};
  }

 private:
  PairGeometry(Real h_, Real r_, Real inv_r_, Real g_dr_, Real dp_lin_, Real dissipative_)
      : h(h_), r(r_), inv_r(inv_r_), g_dr(g_dr_), dp_lin(dp_lin_), dissipative(dissipative_) {}
};

//! The pressure-difference term delta = p_L - p_R - Delta of Eq. 4's u* (Delta: what numerics.u_star_dp removes).
//! Through the continuity equation it is the scheme's density diffusion; in a fluid pair its rate of change of the
//! Tait internal energy sum_a m_a e(rho_a) is -K (p_L - p_R) delta, K = 2 V_a V_b |dW/dr| / (Z_L + Z_R) > 0: with
//! Delta = 0 (Eq. 4 as written) it only dissipates, with Delta != 0 (zero at rest) it can feed energy in wherever
//! the pressures differ from the hydrostatic (or linear) field, e.g. at a truncated kernel (verification/long_run).
//! With `dissipative` it is kept only where delta has the sign of p_L - p_R (a pair of horizontal neighbours always
//! keeps it; a perturbation keeps it towards the neighbours its sign faces), so the term never adds energy and is
//! still zero at rest.
inline Real u_star_dp_term(Real dp, Real Delta, Real dissipative) {
  const Real delta = dp - Delta;
  const bool keep = (dp * delta > 0) | (dissipative == 0);  // no short circuit: a blend in the vectorised pair loop
  return keep ? delta : Real(0);
}

//! Star (interface) values: normal velocity u* [m/s] and pressure p* [Pa].
struct StarState {
  Real u_star;
  Real p_star;
};

//! The pair solve as the rate sweep calls it, with sqrt(rho_L), sqrt(rho_R) that it keeps per particle:
//! solvers that need no square root of the densities ignore them (pvrs_limited.hpp overloads this).
template <class Solver>
StarState star(const Solver& solver, const FaceState& L, const FaceState& R, const PairGeometry& g, Real /*sqrt_rho_L*/,
               Real /*sqrt_rho_R*/) {
  return solver(L, R, g);
}

}  // namespace sph::riemann
