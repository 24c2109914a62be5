//! \file test_wedge.cpp
//! \brief Unit tests of the wedge-entry references (exact/wedge_entry.hpp) and of the wedge_2d builder:
//! Wagner's closed forms against values worked by hand, the similarity table's rows, and the builder's geometry
//! (dummies dx/2 inside each face on its own lattice, no fluid within dx/2 of the body, the named points on the
//! faces, mirror symmetry) and its rejections of bad input naming the key.
#define BOOST_TEST_MODULE wedge
#include <cmath>
#include <string>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "exact/wedge_entry.hpp"
#include "run/case_spec.hpp"
#include "unit/scene_support.hpp"
#include "unit/test_support.hpp"

using sph::test::log;
using sph::test::point;

namespace {
const std::string kCase = std::string(SLAMSPH_SOURCE_DIR) + "/verification/wedge_entry/wedge.toml";
const double kDeg = M_PI / 180.0;

std::string rejection(const std::vector<std::string>& overrides) { return sph::test::builder_rejection<2>(kCase, overrides); }
}  // namespace

BOOST_AUTO_TEST_CASE(wagner_closed_forms) {
  const sph::exact::Wagner w30{30 * kDeg}, w10{10 * kDeg};
  // C = pi / (2 tan 30) = pi sqrt(3) / 2 = 2.720699
  SPH_CHECK(log().near_rel("Wagner dc/dt / V at 30 deg", w30.c_dot_over_V(), M_PI * std::sqrt(3.0) / 2.0, 1e-14, "pi / (2 tan 30) = pi sqrt(3)/2"));
  SPH_CHECK(log().near_rel("Wagner leading-order Cp_max at 30 deg", w30.cp_max_leading(), 3.0 * M_PI * M_PI / 4.0, 1e-14,
                           "pi^2 / (4 tan^2 30) = 3 pi^2 / 4 = 7.4022"));
  SPH_CHECK(log().near_rel("Wagner leading-order Cp_max at 10 deg against Jain et al. 2022 Table 1 (ASM x 2)", w10.cp_max_leading(),
                           2.0 * 39.68, 2e-3, "their asymptotic column at 10 deg, 39.68 in units of rho V^2 (4 digits)"));
  SPH_CHECK(log().near_rel("Wagner F/(rho V^3 t) at 30 deg", w30.force_coefficient(), std::pow(M_PI, 3) * 3.0 / 4.0, 1e-14,
                           "pi^3 / (4 tan^2 30) = 23.255"));
  // the outer pressure: at the apex 2C; its maximum 1 + C^2 at xi^2 = 1 - 1/C^2
  SPH_CHECK(log().near_rel("Wagner outer Cp at the apex, 30 deg", w30.cp_outer(0.0), 2.0 * w30.c_dot_over_V(), 1e-14, "xi = 0: 2C"));
  const double C = w30.c_dot_over_V(), xi_m = std::sqrt(1.0 - 1.0 / (C * C));
  SPH_CHECK(log().near_rel("Wagner outer Cp at its maximum, 30 deg", w30.cp_outer(xi_m), w30.cp_max_outer(), 1e-12,
                           "d/dxi of 2C s - s^2 + 1 (s = 1/sqrt(1 - xi^2)) vanishes at s = C: 1 + C^2"));
  SPH_CHECK(log().at_most("Wagner outer Cp just off its maximum is lower (30 deg)",
                          std::max(w30.cp_outer(xi_m - 1e-3), w30.cp_outer(xi_m + 1e-3)) - w30.cp_max_outer(), 0.0, "a maximum"));
  SPH_CHECK(log().holds("Wagner outer Cp is undefined at |xi| >= 1", std::isnan(w30.cp_outer(1.0)) && std::isnan(w30.cp_outer(-1.2)),
                        "the outer solution lives on the wetted part |x| < c"));
  SPH_CHECK(log().near("Wagner wetted edge z/(Vt) (any deadrise)", w10.z_over_Vt(1.0), M_PI / 2.0 - 1.0, 1e-14,
                       "the face at x = c lies c tan(beta) - V t = (pi/2 - 1) V t above the still water"));
}

BOOST_AUTO_TEST_CASE(similarity_table) {
  SPH_CHECK(log().near_rel("similarity Cp_max at 30 deg", sph::exact::similarity_row(30).cp_max, 6.927, 2e-3,
                           "Faltinsen 2005 Table 8.3 as quoted secondhand (6.927); Jain et al. 2022 Table 1: 3.46 x 2 = 6.92"));
  SPH_CHECK(log().near_rel("similarity Cp_max at 10 deg", sph::exact::similarity_row(10).cp_max, 77.85, 2e-3,
                           "Faltinsen 2005 Table 8.3 as quoted secondhand (77.85); Jain et al. 2022 Table 1: 38.92 x 2 = 77.84"));
  bool below = true;
  for (const auto& r : sph::exact::similarity_table()) below = below && r.cp_max < sph::exact::Wagner{r.beta_deg * kDeg}.cp_max_leading();
  SPH_CHECK(log().holds("the similarity Cp_max lies below Wagner's pi^2/(4 tan^2 beta) at every tabulated angle", below,
                        "Wagner's linearised theory overpredicts the peak (Zhao & Faltinsen 1993)"));
  std::string err;
  try {
    sph::exact::similarity_row(12.5);
  } catch (const sph::InputError& e) {
    err = e.what();
  }
  SPH_CHECK(log().holds("an angle the table lacks is an error naming the rows", err.find("12.5") != std::string::npos && err.find("30") != std::string::npos,
                        "no silent interpolation"));
}

BOOST_AUTO_TEST_CASE(builder_geometry) {
  for (double beta : {30.0, 10.0}) {
    const double dx = 0.004;
    const auto spec = sph::run::load_case(kCase, {"run.dx=0.004", "geometry.deadrise_deg=" + std::to_string(beta), "geometry.height=0.2",
                                                  "geometry.point_fraction=[0.5]", "geometry.fraction_time=0.01"});
    const auto s = sph::cases::build_scene<2>(spec);
    const sph::Vec<2> apex = point(s, "apex");
    const double b = beta * kDeg, tb = std::tan(b);
    const std::string at = std::to_string(static_cast<int>(beta)) + " deg: ";
    // every body dummy below the knuckles lies (j + 1/2) dx inside a face, j = 0.. wedge_layers - 1
    double worst = 0, d_min_fluid = 1e9;
    long face_dummies = 0, left = 0, right = 0;
    for (sph::Index i = 0; i < s.walls.size(); ++i) {
      if (s.walls.body[i] < 0) continue;
      const sph::Vec<2> r = s.walls.x[i] - apex;
      if (r[1] >= 0.25 * tb) continue;
      const double n = -std::fabs(r[0]) * std::sin(b) + r[1] * std::cos(b);  // distance into the body from the nearer face
      worst = std::max(worst, std::fabs(n / dx - std::floor(n / dx) - 0.5));
      ++face_dummies;
      (r[0] > 0 ? right : left) += 1;
    }
    for (sph::Index i = 0; i < s.fluid.size(); ++i) {
      const sph::Vec<2> r = s.fluid.x[i] - apex;
      if (std::fabs(r[0]) > 0.25 || r[1] > 0.2) continue;
      const double n = -std::fabs(r[0]) * std::sin(b) + r[1] * std::cos(b);
      d_min_fluid = std::min(d_min_fluid, -n);
    }
    SPH_CHECK(log().near(at + "face dummies on their face's lattice: max |n/dx - (j + 1/2)|", worst, 0.0, 1e-9,
                         "each face's dummies at (j + 1/2) dx from it: the fluid meets a straight face"));
    SPH_CHECK(log().near(at + "face dummies: left minus right", static_cast<double>(left - right), 0.0, 0.0, "the wedge is symmetric"));
    SPH_CHECK(log().at_least(at + "face dummies", static_cast<double>(face_dummies), 2.0 * 4 * std::floor(0.25 / std::cos(b) / dx) * 0.9,
                             "two faces of wedge_layers rows along 0.25 m / cos(beta): at least 90 % of that count"));
    SPH_CHECK(log().at_least(at + "closest fluid particle to a face [dx]", d_min_fluid / dx, 0.5 - 1e-9,
                             "fluid lattice points within dx/2 of the body are left out"));
    const sph::Vec<2> r2 = point(s, "R2") - apex, l2 = point(s, "L2") - apex;
    SPH_CHECK(log().near(at + "point R2 at its distance along the right face [m]", r2.norm(), 0.05, 1e-12, "geometry.point_distance[1]"));
    SPH_CHECK(log().near(at + "point R2 on the face: angle [rad]", std::atan2(r2[1], r2[0]), b, 1e-12, "the face rises at the deadrise"));
    SPH_CHECK(log().near(at + "L2 mirrors R2 [m]", (l2 + sph::Vec<2>(r2[0], -r2[1])).norm(), 0.0, 1e-12, "mirror symmetry"));
    const double c = M_PI * 1.0 * 0.01 / (2.0 * tb);
    SPH_CHECK(log().near(at + "point RF1 at half Wagner's c(0.01 s) [m]", (point(s, "RF1") - apex)[0], 0.5 * c, 1e-12,
                         "geometry.point_fraction = 0.5 of c = pi V t / (2 tan beta)"));
  }
}

BOOST_AUTO_TEST_CASE(builder_rejections) {
  const std::string e1 = rejection({"geometry.height=0.01"});
  SPH_CHECK(log().holds("a wedge lower than its faces is rejected naming geometry.height", e1.find("geometry.height") != std::string::npos,
                        "bad input names the key"));
  const std::string e2 = rejection({"geometry.wedge_x=0.1"});
  SPH_CHECK(log().holds("a wedge outside the tank is rejected naming geometry.wedge_x", e2.find("geometry.wedge_x") != std::string::npos,
                        "bad input names the key"));
  const std::string e3 = rejection({"geometry.point_fraction=[0.5]"});
  SPH_CHECK(log().holds("point_fraction without fraction_time is rejected naming both", e3.find("fraction_time") != std::string::npos,
                        "a fraction of c(t) needs its t"));
  const std::string e4 = rejection({"geometry.point_distance=[1.0]"});
  SPH_CHECK(log().holds("a point beyond the knuckle is rejected naming geometry.point_distance", e4.find("point_distance") != std::string::npos,
                        "bad input names the key"));
  const std::string e5 = rejection({"geometry.deadrise_deg=75"});
  SPH_CHECK(log().holds("a deadrise above 60 deg is rejected naming geometry.deadrise_deg", e5.find("deadrise_deg") != std::string::npos,
                        "the allowed range (0, 60] deg"));
}
