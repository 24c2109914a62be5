//! \file test_sensor.cpp
//! \brief Unit tests of the sensor-face quadrature of pressure probes (solver/io/probes.hpp: a probe may average
//! over its sensor's diameter, method.md §10 item 6): the weights sum to 1, every point lies on the face (normal
//! to [[probe]] normal, within the radius), and the mean of polynomials over the segment (2D) and disc (3D)
//! is exact to round-off up to the degree the Gauss-Legendre rule integrates exactly.
#define BOOST_TEST_MODULE sensor
#include "unit/test_support.hpp"

#include <cmath>

#include "cases/builders.hpp"
#include "io/probes.hpp"
#include "run/case_spec.hpp"

using sph::Real;
using sph::Vec;
using sph::test::log;

BOOST_AUTO_TEST_CASE(segment_mean_2d) {
  const Real d = 0.01;
  const Vec<2> n = Vec<2>(1.0, 2.0).normalized();
  const auto st = sph::io::sensor_stencil<2>(Vec<2>(1.0, 2.0), d);
  Real w = 0, s2 = 0, s14 = 0, off_plane = 0, r_max = 0;
  for (const auto& [x, wi] : st) {
    w += wi;
    const Real s = x.norm();
    s2 += wi * s * s;
    s14 += wi * std::pow(s, 14);
    off_plane = std::max(off_plane, std::fabs(x.dot(n)));
    r_max = std::max(r_max, s);
  }
  SPH_CHECK(log().near("sensor 2D: weights sum", w, 1.0, 1e-14, "a mean: the weights of the 8 Gauss-Legendre points over the segment sum to 1"));
  SPH_CHECK(log().near_rel("sensor 2D: mean of s^2 / (d^2/12)", s2 / (d * d / 12.0), 1.0, 1e-12, "8-point Gauss-Legendre is exact to degree 15"));
  SPH_CHECK(log().near_rel("sensor 2D: mean of s^14 / ((d/2)^14/15)", s14 / (std::pow(0.5 * d, 14) / 15.0), 1.0, 1e-12,
                           "degree 14 <= 15: still exact"));
  SPH_CHECK(log().at_most("sensor 2D: |offset . n| / d", off_plane / d, 1e-14, "the points lie on the face (along the tangent)"));
  SPH_CHECK(log().at_most("sensor 2D: max |offset| / (d/2)", r_max / (0.5 * d), 1.0, "the points lie within the face"));
}

BOOST_AUTO_TEST_CASE(disc_mean_3d) {
  const Real d = 0.02, R = 0.5 * d;
  const Vec<3> n = Vec<3>(0.3, -0.4, 1.0).normalized();
  const auto st = sph::io::sensor_stencil<3>(Vec<3>(0.3, -0.4, 1.0), d);
  const Vec<3> a = (Vec<3>::UnitX() - n.x() * n).normalized();  // an in-face direction
  Real w = 0, r2 = 0, x4 = 0, off_plane = 0, r_max = 0;
  for (const auto& [x, wi] : st) {
    w += wi;
    r2 += wi * x.squaredNorm();
    x4 += wi * std::pow(x.dot(a), 4);
    off_plane = std::max(off_plane, std::fabs(x.dot(n)));
    r_max = std::max(r_max, x.norm());
  }
  SPH_CHECK(log().near("sensor 3D: weights sum", w, 1.0, 1e-14, "a mean over the disc: weights sum to 1"));
  SPH_CHECK(log().near_rel("sensor 3D: mean of r^2 / (R^2/2)", r2 / (R * R / 2.0), 1.0, 1e-12,
                           "4 radial Gauss-Legendre points with weight r: exact for r^3; the angles are uniform"));
  SPH_CHECK(log().near_rel("sensor 3D: mean of (x.a)^4 / (R^4/8)", x4 / (std::pow(R, 4) / 8.0), 1.0, 1e-12,
                           "mean of r^4 cos^4 over the disc = (R^4/3)(3/8): exact (radial degree 5 <= 7, angular degree 4 < 12)"));
  SPH_CHECK(log().at_most("sensor 3D: |offset . n| / d", off_plane / d, 1e-14, "the points lie in the face"));
  SPH_CHECK(log().at_most("sensor 3D: max |offset| / R", r_max / R, 1.0, "the points lie within the face"));
}

BOOST_AUTO_TEST_CASE(point_probe_is_one_point) {
  const auto st = sph::io::sensor_stencil<2>(Vec<2>(0.0, 1.0), 0.0);
  SPH_CHECK(log().holds("sensor of diameter 0 = the point probe", st.size() == 1 && st[0].first.isZero(0.0) && st[0].second == 1.0,
                        "diameter 0 (the default) keeps the point value, bit for bit"));
}

BOOST_AUTO_TEST_CASE(sensor_on_a_hydrostatic_tank) {
  // a settled tank (tank_2d, exact hydrostatic start): a sensor on a vertical line at mid-depth reads the mean
  // of a linear field over a symmetric segment, i.e. the point value at its centre
  const std::string text = R"(
[case]
id = "sensor"
builder = "tank_2d"
dimension = 2
[[phase]]
name = "water"
rho0 = 1000.0
c0 = 14.0
gamma = 7.0
[run]
t_end = 0.1
dx = 0.005
[domain]
min = [-0.05, -0.05]
max = [0.25, 0.25]
[geometry]
width = 0.2
water_depth = 0.2
)";
  const auto spec = sph::run::parse_case(toml::parse(text), {}, "test");
  sph::Simulation<2> sim(spec, sph::cases::build_scene<2>(spec));
  sim.step();  // one step of the settled tank: builds the cell list the probes search
  const Vec<2> c(0.1, 0.1);
  const auto st = sph::io::sensor_stencil<2>(Vec<2>(1.0, 0.0), 0.04);
  auto at = [&](const Vec<2>& off) { return Vec<2>(c + off); };
  const Real mean = sph::io::sensor_pressure(sim, st, at, 0.2), point = sph::io::probe_pressure(sim, c, 0.2);
  SPH_CHECK(log().near_rel("sensor on a hydrostatic tank: mean over a vertical 40 mm face / point value", mean / point, 1.0, 1e-3,
                           "p is linear in depth, so its mean over a face centred at mid-depth is the centre value; 1e-3 allows "
                           "the Shepard interpolation between lattice rows"));
  const Real expected = 1000.0 * 9.81 * 0.1;
  SPH_CHECK(log().near_rel("sensor on a hydrostatic tank: mean / rho0 g (H - y)", mean / expected, 1.0, 1e-2,
                           "hydrostatic value at the centre, 1 % (the EOS's compressibility and the lattice offset)"));
}
