//! \file convergence.cpp
//! \brief Observed orders (see convergence.hpp).
#include "harness/convergence.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <limits>

namespace sph::harness {

std::vector<double> pairwise_orders(const std::vector<double>& dx, const std::vector<double>& err) {
  std::vector<double> p;
  for (std::size_t k = 0; k + 1 < dx.size() && k + 1 < err.size(); ++k)
    p.push_back(std::log(err[k] / err[k + 1]) / std::log(dx[k] / dx[k + 1]));
  return p;
}

double fitted_order(const std::vector<double>& dx, const std::vector<double>& err, std::size_t finest) {
  const std::size_t n = std::min(dx.size(), err.size());
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t m = std::min(finest, n);
  std::vector<double> lx, ly;
  for (std::size_t k = n - m; k < n; ++k) {
    if (!(err[k] > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    lx.push_back(std::log(dx[k]));
    ly.push_back(std::log(err[k]));
  }
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return c1;
}

bool monotone_decreasing(const std::vector<double>& err) {
  for (std::size_t k = 0; k + 1 < err.size(); ++k)
    if (!(err[k + 1] < err[k])) return false;
  return true;
}

Richardson richardson(const std::vector<double>& h, const std::vector<double>& f) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Richardson out{nan, nan, false, false};
  const std::size_t n = std::min(h.size(), f.size());
  if (n < 3) return out;
  const double h1 = h[n - 1], h2 = h[n - 2], h3 = h[n - 3], f1 = f[n - 1], f2 = f[n - 2], f3 = f[n - 3];
  const double r21 = h2 / h1, r32 = h3 / h2, e21 = f2 - f1, e32 = f3 - f2;  // Celik's eps_21 = phi_2 - phi_1
  if (e21 == 0 || e32 == 0 || !std::isfinite(e21 + e32)) return out;
  const double s = (e32 / e21) > 0 ? 1.0 : -1.0;
  if (s > 0 && e32 / e21 <= std::log(r32) / std::log(r21)) {
    out.diverging = true;
    return out;
  }
  double p = 0, q = 0;
  for (int it = 0; it < 100; ++it) {  // Celik's fixed point: p = |ln|e32/e21| + q(p)| / ln r21
    p = std::fabs(std::log(std::fabs(e32 / e21)) + q) / std::log(r21);
    q = std::log((std::pow(r21, p) - s) / (std::pow(r32, p) - s));
  }
  out.order = p;
  out.gci_fine = 1.25 * std::fabs(e21 / f1) / (std::pow(r21, p) - 1.0);
  out.oscillatory = s < 0;
  return out;
}

}  // namespace sph::harness
