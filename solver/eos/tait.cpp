//! \file tait.cpp
//! \brief Tait EOS construction, validation and option parsing (paper Eq. 6, 10; method.md §3.1).
#include "eos/tait.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace sph::eos {

namespace {
void require(bool ok, const std::string& what, Real value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg.precision(17);
  msg << "Tait EOS: " << what << " = " << value << " is not allowed (" << allowed << ")";
  throw InputError(msg.str());
}
}  // namespace

Tait::Tait(Real rho0, Real c0, Real gamma, bool clip_negative)
    : rho0_(rho0), c0_(c0), gamma_(gamma) {
  require(std::isfinite(rho0) && rho0 > 0.0, "rho0", rho0, "finite and > 0 kg/m^3");
  require(std::isfinite(c0) && c0 > 0.0, "c0", c0, "finite and > 0 m/s");
  require(std::isfinite(gamma) && gamma > 1.0, "gamma", gamma, "finite and > 1");
  B_ = c0 * c0 * rho0 / gamma;
  p_min_ = clip_negative ? 0.0 : -B_;
  half_ = 0.5 * (gamma - 1.0);
  if (half_ == std::floor(half_) && half_ >= 1.0 && half_ <= 8.0) half_int_ = static_cast<int>(half_);
}

PressureCutoff parse_pressure_cutoff(const std::string& value, const std::string& key) {
  if (value == "both_phases") return PressureCutoff::both_phases;
  if (value == "water_only") return PressureCutoff::water_only;
  if (value == "none") return PressureCutoff::none;
  throw InputError(key + " = \"" + value + "\" is not allowed (one of \"both_phases\", \"water_only\", \"none\")");
}

std::string to_string(PressureCutoff c) {
  switch (c) {
    case PressureCutoff::both_phases: return "both_phases";
    case PressureCutoff::water_only: return "water_only";
    case PressureCutoff::none: return "none";
  }
  return "?";
}

}  // namespace sph::eos
