//! \file summary.cpp
//! \brief The validation summary's comparisons and per-class statistics (see summary.hpp).
#include "harness/summary.hpp"

#include <cmath>
#include <cstdlib>
#include <map>

namespace sph::harness {

std::string quantity_class(const std::string& check) {
  static const std::vector<std::pair<std::string, std::string>> words = {
      {"impulse", "impulses"}, {"time", "times"},     {"force", "forces"},
      {"front", "front positions"}, {"speed", "speeds"}, {"peak", "peak pressures"}};
  for (const auto& [w, c] : words)
    if (check.find(w) != std::string::npos) return c;
  return "other";
}

std::optional<Comparison> as_comparison(const CheckRecord& r) {
  if (r.precondition) return std::nullopt;
  const char* s = r.expected.c_str();
  char* end = nullptr;
  const double ref = std::strtod(s, &end);
  if (end == s || !std::isfinite(ref) || ref == 0.0) return std::nullopt;
  const std::string rest(end);
  double tol = 0;
  if (rest.rfind(" (rel ", 0) == 0) tol = std::strtod(rest.c_str() + 6, nullptr);
  else if (rest.rfind(" +- ", 0) == 0) tol = std::strtod(rest.c_str() + 4, nullptr) / std::fabs(ref);
  else return std::nullopt;
  if (!(tol > 0)) return std::nullopt;
  return Comparison{r, quantity_class(r.check), ref, tol, (r.measured - ref) / std::fabs(ref)};
}

std::vector<QuantityStats> quantity_stats(const std::vector<Comparison>& c) {
  std::map<std::string, std::vector<double>> errors;
  for (const auto& x : c) errors[x.quantity].push_back(x.error);
  std::vector<QuantityStats> out;
  for (const auto& [q, e] : errors) {
    QuantityStats s{q, static_cast<int>(e.size()), 0, 0};
    for (double v : e) s.bias += v / s.n;
    for (double v : e) s.spread += (v - s.bias) * (v - s.bias);
    s.spread = s.n > 1 ? std::sqrt(s.spread / (s.n - 1)) : 0.0;
    out.push_back(s);
  }
  return out;
}

}  // namespace sph::harness
