//! \file convergence.hpp
//! \brief Observed orders of convergence: pairwise p_k = ln(e_k/e_{k+1}) / ln(dx_k/dx_{k+1}) (Roache) and
//! the least-squares slope of ln e against ln dx over the finest n points (MOOSE), by gsl_fit_linear; the
//! generalised Richardson extrapolation of a quantity (no exact value) over three levels (Celik et al. 2008).
#pragma once

#include <vector>

namespace sph::harness {

std::vector<double> pairwise_orders(const std::vector<double>& dx, const std::vector<double>& err);
//! Least-squares slope over the last `finest` entries (the ladder is ordered coarse to fine).
double fitted_order(const std::vector<double>& dx, const std::vector<double>& err, std::size_t finest = 3);
//! True when the errors fall strictly along the ladder.
bool monotone_decreasing(const std::vector<double>& err);

//! Generalised Richardson extrapolation (Celik et al. 2008, J. Fluids Eng. 130, 078001) of a quantity f over its
//! finest three levels h (coarse to fine, any refinement ratios): the observed order p and the fine-grid
//! convergence index GCI = 1.25 |f_1 - f_2| / |f_1| / (r_21^p - 1). Oscillatory convergence (the two changes of
//! opposite sign) is flagged and still gets Celik's |.| order. Diverging (flagged, order and GCI nan): changes of
//! one sign that shrink too little for any p > 0 of f = f0 + C h^p, i.e. e32/e21 <= ln r32 / ln r21 (the p -> 0
//! limit of (h3^p - h2^p)/(h2^p - h1^p)); Celik's |.| form would give such a sequence a spurious positive order.
//! All nan when a change is zero or fewer than three levels are given.
struct Richardson {
  double order, gci_fine;
  bool oscillatory, diverging;
};
Richardson richardson(const std::vector<double>& h, const std::vector<double>& f);

}  // namespace sph::harness
