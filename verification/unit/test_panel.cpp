//! \file test_panel.cpp
//! \brief Unit tests of the panel_2d builder (issue 6): the LNG preset (validation/lng_panel/panel.toml)
//! is placed as its README states (the left corner 25.7 mm and the right dent 12.6 mm above the left
//! dent tip at 4 deg: exact values from the preset dimensions), no fluid particle lies in the panel,
//! the fluid keeps at least dx/2 from it, the body's dummies cover the kernel support inside the face,
//! changing a dimension in the case file moves the geometry, and bad panel descriptions are rejected
//! naming the key.
#define BOOST_TEST_MODULE panel
#include <cmath>
#include <string>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "run/case_spec.hpp"
#include "unit/test_support.hpp"

using sph::test::log;

namespace {
const std::string kCase = std::string(SLAMSPH_SOURCE_DIR) + "/validation/lng_panel/panel.toml";

sph::Vec<2> point(const sph::Scene<2>& s, const std::string& name) {
  for (const auto& [n, x] : s.points)
    if (n == name) return x;
  throw sph::InputError("no point " + name);
}

std::string rejection(const std::vector<std::string>& overrides) {
  try {
    sph::cases::build_scene<2>(sph::run::load_case(kCase, overrides));
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

BOOST_AUTO_TEST_CASE(lng_preset_geometry) {
  const auto spec = sph::run::load_case(kCase, {"run.dx=0.008", "geometry.gap=0.02"});
  const auto s = sph::cases::build_scene<2>(spec);
  const sph::Vec<2> pivot = point(s, "pivot"), lc = point(s, "left_corner"), rd = point(s, "bubble_2");
  const double th = 4.0 * M_PI / 180.0;
  // from the preset: left corner (0, 0) and pivot (0.06, -0.03) in panel coordinates; right dent inner tip (0.225, -0.03)
  const double lc_exact = -0.06 * std::sin(th) + 0.03 * std::cos(th), rd_exact = 0.165 * std::sin(th);
  SPH_CHECK(log().near("left corner above the left dent tip at 4 deg [m]", lc[1] - pivot[1], lc_exact, 1e-12,
                       "rotation about the left dent tip: -0.06 sin 4 + 0.03 cos 4 = 0.025742 m (README: INFER 25-30 mm)"));
  SPH_CHECK(log().near("right dent inner tip above the left dent tip [m]", rd[1] - pivot[1], rd_exact, 1e-12,
                       "0.165 m along the face at 4 deg: 0.165 sin 4 = 0.011510 m"));
  SPH_CHECK(log().near("pivot above the water surface [m]", pivot[1] - std::floor(0.5 / 0.008 + 1e-9) * 0.008, 0.02, 1e-12,
                       "geometry.gap is the height of the rotation centre above the still water"));
  // fluid clear of the panel: distance from every fluid particle to the nearest body dummy
  double d_min = 1e9, body_dummies = 0;
  for (sph::Index d = 0; d < s.walls.size(); ++d) {
    if (s.walls.body[d] < 0) continue;
    ++body_dummies;
    for (sph::Index a = 0; a < s.fluid.size(); ++a) d_min = std::min(d_min, (s.fluid.x[a] - s.walls.x[d]).norm());
  }
  const double area = 0.5 * 0.06 + 2 * 0.03 * 0.03;  // face block plus two dents [m^2]
  SPH_CHECK(log().at_least("body dummies / (section area / dx^2)", body_dummies / (area / (0.008 * 0.008)), 0.9,
                           "the shell (5 layers >= 3h) is deeper than half the 7.5 dx thick panel, so the whole section is dummies; "
                           "the lattice loses less than 10 % at the edges (62 of 62.5 columns, 7 of 7.5 rows)"));
  SPH_CHECK(log().at_least("closest fluid particle to a panel dummy / dx", d_min / 0.008, 0.7,
                           "fluid is removed within dx/2 of the outline and the dummies sit at least dx/2 inside it, on a rotated lattice: >= ~0.7 dx"));
  // a dimension change in the case file moves the geometry, no code involved
  const auto s2 = sph::cases::build_scene<2>(sph::run::load_case(kCase, {"run.dx=0.008", "geometry.gap=0.02", "geometry.dent_protrusion=[0.04, 0.04]"}));
  SPH_CHECK(log().near("left corner above the dent tip with 40 mm dents [m]", point(s2, "left_corner")[1] - point(s2, "pivot")[1],
                       -0.06 * std::sin(th) + 0.04 * std::cos(th), 1e-12, "issue 6: a reader changes a panel dimension in the case file"));
}

BOOST_AUTO_TEST_CASE(bad_panels_are_rejected) {
  struct Rule {
    std::string what, set, key;
  };
  const Rule rules[] = {
      {"dent lists of different lengths", "geometry.dent_width=[0.03]", "geometry.dent_x"},
      {"dent outside the face", "geometry.dent_x=[0.06, 0.49]", "geometry.dent_x[1]"},
      {"overlapping dents", "geometry.dent_x=[0.06, 0.07]", "geometry.dent_x[1]"},
      {"chamfer wider than the dent", "geometry.dent_chamfer=[0.02, 0.0]", "geometry.dent_chamfer[0]"},
      {"panel touching the water", "geometry.gap=0.001", "geometry.gap"},
      {"panel above the lid", "geometry.gap=0.3", "geometry.air_height"},
      {"probe inside the panel", "geometry.probe_y=[0.01, -0.015, 0.0, 0.0, 0.0]", "geometry.probe_x/probe_y[0]"},
      {"unknown rotation centre", "geometry.rotation_centre=\"middle\"", "geometry.rotation_centre"},
      {"panel out of the tank", "geometry.panel_x=1.2", "geometry.panel_x"},
  };
  for (const auto& r : rules) {
    const std::string msg = rejection({"run.dx=0.008", r.set});
    SPH_CHECK(log().holds("rejects " + r.what + " (--set " + r.set + ") naming " + r.key, !msg.empty() && msg.find(r.key) != std::string::npos,
                          "issue 6 / 7: a bad panel gets one message naming the key; got: " + (msg.empty() ? "accepted" : msg)));
  }
}
