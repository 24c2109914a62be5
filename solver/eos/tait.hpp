//! \file tait.hpp
//! \brief Tait equation of state, paper Eq. 6 and its inverse Eq. 10 (method.md §3.1):
//!   p = B[(rho/rho0)^gamma - 1],  B = c0^2 rho0 / gamma,  c(rho) = c0 (rho/rho0)^((gamma-1)/2),
//!   rho(p) = rho0 (1 + p/B)^(1/gamma).
//! Pressures are gauge. The pressure cut-off (p < p_min => p = p_min) is a named option, see
//! PressureCutoff; with no cut-off p_min = -B, where the absolute pressure p + B vanishes.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "core/types.hpp"

namespace sph::eos {

//! Which phases clip negative gauge pressure to zero (method.md §3.1 [U]).
//!  both_phases: the literal paper ("p < 0 => p = 0" for the fluid), the default;
//!  water_only:  the heavy phase is clipped, air keeps its suction down to p = -B (vacuum);
//!  none:        no phase is clipped (for comparison with exact solutions with p* < 0).
enum class PressureCutoff { both_phases, water_only, none };

//! Parses "both_phases" | "water_only" | "none"; throws InputError naming `key` otherwise.
PressureCutoff parse_pressure_cutoff(const std::string& value, const std::string& key);
std::string to_string(PressureCutoff c);

class Tait {
 public:
  //! rho0 [kg/m^3] > 0, c0 [m/s] > 0, gamma > 1; clip: whether p is clipped at 0.
  Tait(Real rho0, Real c0, Real gamma, bool clip_negative);

  Real rho0() const { return rho0_; }
  Real c0() const { return c0_; }
  Real gamma() const { return gamma_; }
  //! B = c0^2 rho0 / gamma [Pa].
  Real B() const { return B_; }
  bool clips() const { return p_min_ == 0.0; }
  //! Lowest pressure the EOS returns: 0 with the cut-off, -B without [Pa].
  Real p_min() const { return p_min_; }

  //! Eq. 6 (with the cut-off when enabled) [Pa].
  Real pressure(Real rho) const {
    const Real p = pressure_raw(rho);
    return p < p_min_ ? p_min_ : p;
  }
  //! Eq. 6 without any cut-off [Pa]: (rho/rho0)^gamma = x q^2 with q = x^((gamma-1)/2), the factor of
  //! c(rho), so that pressure and sound speed share one power (none for an odd integer gamma, water's 7).
  Real pressure_raw(Real rho) const {
    const Real x = rho / rho0_, q = half_power(x);
    return B_ * (x * q * q - 1.0);
  }
  //! p(rho) and c(rho) together (the hot loop of the time stepping): one power of x.
  void state(Real rho, Real& p, Real& c) const {
    const Real x = rho / rho0_, q = half_power(x);
    const Real pr = B_ * (x * q * q - 1.0);
    p = pr < p_min_ ? p_min_ : pr;
    c = c0_ * q;
  }
  //! Eq. 10, the inverse EOS; requires p > -B [kg/m^3].
  Real density(Real p) const { return rho0_ * std::pow(1.0 + p / B_, 1.0 / gamma_); }
  //! Exact hydrostatic pressure at `depth` [m] below a level of pressure p_top [Pa] under gravity g [m/s^2],
  //! from dp/dz = rho(p) g with Eq. 10: (1 + p/B)^(1-1/gamma) = (1 + p_top/B)^(1-1/gamma) + (1-1/gamma) rho0 g depth / B.
  Real hydrostatic_pressure(Real p_top, Real depth, Real g) const {
    const Real k = 1.0 - 1.0 / gamma_;
    return B_ * (std::pow(std::pow(1.0 + p_top / B_, k) + k * rho0_ * g * depth / B_, 1.0 / k) - 1.0);
  }
  //! c = sqrt(dp/drho) = c0 (rho/rho0)^((gamma-1)/2) [m/s].
  Real sound_speed(Real rho) const { return c0_ * half_power(rho / rho0_); }

 private:
  //! x^((gamma-1)/2): repeated products when the exponent is an integer 1..8 (gamma = 3, 5, 7, ...), else pow.
  Real half_power(Real x) const {
    if (half_int_ == 0) return std::pow(x, half_);
    Real q = x;
    for (int k = 1; k < half_int_; ++k) q *= x;
    return q;
  }

  Real rho0_, c0_, gamma_, B_, p_min_;
  Real half_ = 0;    //!< (gamma - 1)/2
  int half_int_ = 0; //!< half_ when it is an integer in 1..8, else 0
};

//! The per-phase cut-off flag implied by `cutoff` for a phase that is (or is not) the heavy phase.
inline bool cutoff_clips(PressureCutoff cutoff, bool is_heavy_phase) {
  return cutoff == PressureCutoff::both_phases ||
         (cutoff == PressureCutoff::water_only && is_heavy_phase);
}

}  // namespace sph::eos
