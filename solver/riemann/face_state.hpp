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

//! Pair geometry used by the dissipation limiter: smoothing length h and distance r = |r_a - r_b| [m];
//! dp_hydro: the hydrostatic part of p_L - p_R [Pa], removed from the u* of the pressure-based solvers
//! (numerics.well_balanced; 0: the paper's Eq. 4).
struct PairGeometry {
  Real h;
  Real r;
  Real dp_hydro = 0;
};

//! Star (interface) values: normal velocity u* [m/s] and pressure p* [Pa].
struct StarState {
  Real u_star;
  Real p_star;
};

}  // namespace sph::riemann
