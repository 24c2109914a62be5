//! \file wedge_entry.hpp
//! \brief Water entry of a symmetric 2D wedge of deadrise beta at constant speed V into still, incompressible
//! water without gravity: Wagner's (1932) theory and the tabulated similarity solution. Wagner: wetted
//! half-width c = pi V t / (2 tan beta); outer pressure p = rho V c' c / sqrt(c^2 - x^2) - rho V^2 x^2 / (2 (c^2 - x^2))
//! on |x| < c (Jain et al. 2022, Eq. 10); force per metre F = rho pi c c' V (added mass rho pi c^2 / 2).
//! Cp = (p - p_atm) / (rho V^2 / 2). Similarity values: see kSimilarityTable and verification/wedge_entry/README.md.
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace sph::exact {

//! Wagner's theory for deadrise beta [rad] (0 < beta < pi/2).
struct Wagner {
  Real beta;  //!< deadrise [rad]

  //! dc/dt / V = pi / (2 tan beta) [-]
  Real c_dot_over_V() const;
  //! Wetted half-width c(t) = pi V t / (2 tan beta) [m], t from the apex touching the still-water level.
  Real c(Real V, Real t) const;
  //! Outer-solution pressure coefficient on the face at |x| < c, xi = x / c: Cp = 2 C / sqrt(1 - xi^2) - xi^2 / (1 - xi^2),
  //! C = dc/dt / V (Jain et al. 2022, Eq. 10, over rho V^2 / 2). Undefined (NaN) for |xi| >= 1.
  Real cp_outer(Real xi) const;
  //! Leading-order peak Cp = pi^2 / (4 tan^2 beta) = C^2 (the root of the inner solution, Wagner 1932;
  //! Zhao & Faltinsen 1993's asymptotic value; Jain et al. 2022 Table 1 "ASM" times 2).
  Real cp_max_leading() const;
  //! Maximum of the outer expression over |xi| < 1: 1 + C^2, at xi^2 = 1 - 1/C^2 (C > 1).
  Real cp_max_outer() const;
  //! Vertical force coefficient F / (rho V^3 t) = pi^3 / (4 tan^2 beta) (F = d/dt(rho pi c^2 V / 2)).
  Real force_coefficient() const;
  //! The face point at horizontal distance x from the axis lies z = x tan beta - V t above the still-water
  //! level; in the similarity variable z / (V t) = xi (c / (V t)) tan beta - 1 = xi pi / 2 - 1.
  Real z_over_Vt(Real xi) const;
};

//! One row of the similarity solution (incompressible, no gravity; Dobrovol'skaya 1969, Zhao & Faltinsen 1993).
struct SimilarityRow {
  Real beta_deg;   //!< deadrise [deg]
  Real cp_max;     //!< peak (p - p_atm) / (rho V^2 / 2), Zhao & Faltinsen's composite solution ("COM")
  Real cp_max_exact;  //!< the same from the exact self-similar solution of Wang & Faltinsen 2017 ("EIM")
};

//! The tabulated rows: Jain, Novakovic, Bogaert & van der Meer 2022 (J. Fluid Mech. 934, A26), Table 1, where
//! Cp is p / (rho V^2): the values here are twice theirs. At 10 and 30 deg they agree with Faltinsen 2005
//! (Hydrodynamics of High-Speed Marine Vehicles, Table 8.3) as quoted secondhand: 77.85 and 6.927.
const std::vector<SimilarityRow>& similarity_table();
//! The row of `beta_deg` (InputError when the table has no such angle: no interpolation between rows).
const SimilarityRow& similarity_row(Real beta_deg);

}  // namespace sph::exact
