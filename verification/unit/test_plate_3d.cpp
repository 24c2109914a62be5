//! \file test_plate_3d.cpp
//! \brief Unit tests of the flat_plate_3d builder and the 3D [[body]] keys: the
//! tilted plate's lowest corner lies `gap` above the still water (exact), its dummies fill the block,
//! the fluid keeps clear of it, the default inertia is the uniform block's rotated with the tilt, and
//! bad 3D plates and body keys are rejected naming the key.
#define BOOST_TEST_MODULE plate_3d
#include <cmath>
#include <string>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "run/case_spec.hpp"
#include "unit/scene_support.hpp"
#include "unit/test_support.hpp"

using sph::test::log;
using sph::test::point;

namespace {
const std::string kCase = std::string(SLAMSPH_SOURCE_DIR) + "/verification/restart/plate_3d.toml";

std::string rejection(const std::vector<std::string>& overrides) { return sph::test::builder_rejection<3>(kCase, overrides); }
}  // namespace

BOOST_AUTO_TEST_CASE(tilted_plate_geometry) {
  const double dx = 0.02;
  const auto spec = sph::run::load_case(kCase, {"geometry.plate_tilt=[10.0, -6.0]", "geometry.gap=-0.05", "geometry.plate_thickness=0.16"});
  const auto s = sph::cases::build_scene<3>(spec);
  const sph::Vec<3> low = point(s, "lowest"), water = point(s, "water_level");
  SPH_CHECK(log().near("3D plate: lowest corner above the still water [m]", low[2] - water[2], -0.05, 1e-12,
                       "geometry.gap (-0.05 m: partly submerged) is the height of the tilted plate's lowest corner above the still-water level"));
  // the lowest body dummy sits half a spacing inside the lowest corner along the body axes
  double z_min = 1e9, n_body = 0, d_min = 1e9;
  for (sph::Index d = 0; d < s.walls.size(); ++d) {
    if (s.walls.body[d] < 0) continue;
    ++n_body;
    z_min = std::min(z_min, s.walls.x[d][2]);
    for (sph::Index a = 0; a < s.fluid.size(); ++a) d_min = std::min(d_min, (s.fluid.x[a] - s.walls.x[d]).norm());
  }
  const double nl = 10, nb = 10, nt = 8;  // 0.2 m x 0.2 m x 0.16 m over dx = 0.02 m
  SPH_CHECK(log().near("3D plate: body dummies = nl nb nt", n_body, nl * nb * nt, 0.0,
                       "a block of 10 x 10 x 8 dummies on the plate's own lattice"));
  SPH_CHECK(log().at_least("3D plate: fluid distance to the body dummies / dx", d_min / dx, 0.7,
                           "lattice points within the plate grown by dx/4 are left out: the fluid starts at least 0.75 dx from the outer dummies"));
  SPH_CHECK(log().within("3D plate: lowest dummy above the lowest corner / dx", (z_min - low[2]) / dx, 0.0, 1.0,
                         "the outer dummies are half a spacing inside the faces; tilted, the corner dummy is less than one spacing above the corner"));
  // inertia: the uniform block's, rotated by the tilt: its trace is invariant, (M/12) 2 (a^2 + b^2 + c^2)
  const auto& I = s.bodies[0].inertia;
  const double a = nl * dx, b = nb * dx, c = nt * dx, M = spec.bodies[0].mass;
  SPH_CHECK(log().near_rel("3D plate: trace of the default inertia / (M/6 (a^2+b^2+c^2))", I.trace() / (M / 6.0 * (a * a + b * b + c * c)), 1.0, 1e-12,
                           "a rotation leaves the trace of the inertia tensor unchanged"));
  SPH_CHECK(log().at_least("3D plate: tilted inertia has products of inertia |I_yz| [kg m^2]", std::fabs(I(1, 2)), 1e-6,
                           "tilted about x (10 deg), the principal axes of the 0.2 x 0.2 x 0.16 m block are no longer the world axes: (I_yz = 0 only for an untilted or cubic block)"));
}

BOOST_AUTO_TEST_CASE(bad_plates_and_body_keys_rejected) {
  struct Rule {
    std::string what, set, key;
  };
  const Rule rules[] = {
      {"a plate thinner than 2 x 3h", "geometry.plate_thickness=0.05", "geometry.plate_thickness"},
      {"a plate wider than the tank", "geometry.plate_width=0.7", "does not fit in the tank"},
      {"a plate below the floor", "geometry.gap=-0.5", "geometry.gap"},
      {"a tilt beyond 89 degrees", "geometry.plate_tilt=[95.0, 0.0]", "geometry.plate_tilt"},
      {"an unknown geometry key", "geometry.plate_heel=3.0", "geometry.plate_heel"},
      {"a 3D inertia as a scalar", "body.plate.inertia=2.0", "body[0].inertia"},
      {"a 3D inertia of two entries", "body.plate.inertia=[1.0, 2.0]", "body[0].inertia"},
      {"an unknown lock", "body.plate.lock=[\"rw\"]", "body[0].lock"},
      {"an angular velocity of the wrong size", "body.plate.angular_velocity=[1.0]", "body[0].angular_velocity"},
      {"a singular inertia tensor", "body.plate.inertia=[1.0, 0.0, 0.0]", "body[0].inertia"},
      {"products of inertia too large", "body.plate.inertia_products=[5.0, 0.0, 0.0]", "body[0].inertia"},
  };
  for (const auto& r : rules) {
    const std::string msg = rejection({r.set});
    SPH_CHECK(log().holds("flat_plate_3d rejects " + r.what + " (--set " + r.set + ") naming " + r.key,
                          !msg.empty() && msg.find(r.key) != std::string::npos,
                          "bad input gets one message naming the key; got: " + (msg.empty() ? "accepted" : msg)));
  }
}
