//! \file summary.hpp
//! \brief The validation summary (the form of the FDS Validation Guide): every check that compares a measured
//! value with a reference value and tolerance ("X (rel t)", "X +- t"), its relative error, and per class of
//! quantity the bias (mean relative error) and spread (its standard deviation).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/checks.hpp"

namespace sph::harness {

struct Comparison {
  CheckRecord record;
  std::string quantity;  //!< class: peak pressures, impulses, forces, times, front positions, speeds, other
  double reference = 0;  //!< the expected value
  double tolerance = 0;  //!< relative tolerance (an absolute one divided by |reference|)
  double error = 0;      //!< (measured - reference) / |reference|
};

struct QuantityStats {
  std::string quantity;
  int n = 0;
  double bias = 0, spread = 0;  //!< mean and standard deviation of the relative errors
};

//! The class of a check, by the first of these words its name holds: impulse, time, force, front, speed, peak.
std::string quantity_class(const std::string& check);
//! The comparison of a record whose expected text names a reference value and a tolerance; none for bounds
//! ("<= b", ">= b", "in [a, b]") and properties ("true").
std::optional<Comparison> as_comparison(const CheckRecord& r);
std::vector<QuantityStats> quantity_stats(const std::vector<Comparison>& c);

}  // namespace sph::harness
