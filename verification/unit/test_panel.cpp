//! \file test_panel.cpp
//! \brief Unit tests of the panel_2d builder on the LNG preset (validation/lng_panel/panel.toml): every edge
//! on a lattice line (the corner and dent-tip heights at 8 and 2 mm, exact from the dimensions and the lattice rule),
//! no fluid in the panel and none closer than dx/2, the dummies filling the lattice panel, every probe on the wetted
//! surface at each spacing of the ladder, a case-file dimension moving the geometry, bad descriptions rejected by key.
#define BOOST_TEST_MODULE panel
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
const std::string kCase = std::string(SLAMSPH_SOURCE_DIR) + "/validation/lng_panel/panel.toml";

std::string rejection(const std::vector<std::string>& overrides) { return sph::test::builder_rejection<2>(kCase, overrides); }
}  // namespace

//! A point of the scene in the panel frame (origin the left corner, x along the face, y = 0 the face).
sph::Vec<2> panel_frame(const sph::Scene<2>& s, const sph::Vec<2>& x, double th) {
  const sph::Vec<2> d = x - point(s, "left_corner");
  return {std::cos(th) * d[0] + std::sin(th) * d[1], -std::sin(th) * d[0] + std::cos(th) * d[1]};
}

BOOST_AUTO_TEST_CASE(lng_preset_geometry) {
  const auto spec = sph::run::load_case(kCase, {"run.dx=0.008", "geometry.gap=0.02"});
  const auto s = sph::cases::build_scene<2>(spec);
  const sph::Vec<2> pivot = point(s, "pivot"), lc = point(s, "left_corner"), rd = point(s, "bubble_2");
  const double th = 4.0 * M_PI / 180.0;
  // The preset on the 8 mm lattice (edges on lattice lines, README "Set-up"): the 30 mm dents become 4 dx = 32 mm wide and
  // deep; the left dent's left edge 0.06 - 0.016 = 5.5 dx goes to 6 dx (ties up): [0.048, 0.080], tip centre (0.064, -0.032);
  // the right dent's 0.24 - 0.016 = 28 dx: [0.224, 0.256], inner tip (0.224, -0.032).
  const double lc_exact = -0.064 * std::sin(th) + 0.032 * std::cos(th), rd_exact = (0.224 - 0.064) * std::sin(th);
  SPH_CHECK(log().near("left corner above the left dent tip at 4 deg, dx = 8 mm [m]", lc[1] - pivot[1], lc_exact, 1e-12,
                       "rotation about the left dent tip of the lattice panel: -0.064 sin 4 + 0.032 cos 4 = 0.027458 m "
                       "(the nominal panel: 0.025742 m, README: INFER 25-30 mm)"));
  SPH_CHECK(log().near("right dent inner tip above the left dent tip, dx = 8 mm [m]", rd[1] - pivot[1], rd_exact, 1e-12,
                       "0.160 m along the face at 4 deg: 0.160 sin 4 = 0.011161 m (nominal 0.165 sin 4 = 0.011510 m)"));
  SPH_CHECK(log().near("pivot above the water surface [m]", pivot[1] - std::floor(0.5 / 0.008 + 1e-9) * 0.008, 0.02, 1e-12,
                       "geometry.gap is the height of the rotation centre above the still water"));
  // fluid clear of the panel: distance from every fluid particle to the nearest body dummy
  double d_min = 1e9, body_dummies = 0;
  for (sph::Index d = 0; d < s.walls.size(); ++d) {
    if (s.walls.body[d] < 0) continue;
    ++body_dummies;
    for (sph::Index a = 0; a < s.fluid.size(); ++a) d_min = std::min(d_min, (s.fluid.x[a] - s.walls.x[d]).norm());
  }
  SPH_CHECK(log().near("body dummies at dx = 8 mm", body_dummies, 63 * 8 + 2 * 4 * 4, 0.0,
                       "the lattice panel is 63 dx wide (0.5 m = 62.5 dx, ties up), 8 dx thick (0.06 m = 7.5 dx) with two 4 x 4 dents, "
                       "and the shell (5 layers) reaches the middle row (3.5 dx from the face): every lattice site of the section is a dummy"));
  SPH_CHECK(log().at_least("closest fluid particle to a panel dummy / dx", d_min / 0.008, 0.7,
                           "fluid is removed within dx/2 of the outline and the dummies sit at least dx/2 inside it, on a rotated lattice: >= ~0.7 dx"));
  // a dimension change in the case file moves the geometry, no code involved
  const auto s2 = sph::cases::build_scene<2>(sph::run::load_case(kCase, {"run.dx=0.008", "geometry.gap=0.02", "geometry.dent_protrusion=[0.04, 0.04]"}));
  SPH_CHECK(log().near("left corner above the dent tip with 40 mm dents, dx = 8 mm [m]", point(s2, "left_corner")[1] - point(s2, "pivot")[1],
                       -0.064 * std::sin(th) + 0.04 * std::cos(th), 1e-12, "a reader changes a panel dimension in the case file (40 mm = 5 dx)"));
  // the paper's 2 mm: 15 dx wide dents, left edges 22.5 dx -> 23 dx (0.046) and 112.5 dx -> 113 dx (0.226)
  const auto s3 = sph::cases::build_scene<2>(sph::run::load_case(kCase, {"run.dx=0.002", "geometry.gap=0.02"}));
  SPH_CHECK(log().near("left corner above the left dent tip at 4 deg, dx = 2 mm [m]", point(s3, "left_corner")[1] - point(s3, "pivot")[1],
                       -0.061 * std::sin(th) + 0.03 * std::cos(th), 1e-12,
                       "the 2 mm lattice panel: the left dent [0.046, 0.076], 0.03 m deep: -0.061 sin 4 + 0.03 cos 4 = 0.025671 m"));
}

// Every probe of the preset on the surface the fluid meets, at every spacing of the LNG ladder (8, 6, 4, 3, 2 mm): the
// body's dummies sit on the lattice (i + 1/2, j + 1/2) dx of the panel frame, and a probe's distance (max norm, panel
// frame) to the nearest dummy is dx/2: 0 would put it on a dummy (inside the wall, where the fluid's kernel sum is
// smaller: P2 on the dent flank at 2 mm off the lattice, no data for 5 ms before its peak), more than dx/2 in the fluid.
BOOST_AUTO_TEST_CASE(probes_on_the_lattice_surface) {
  const double th = 4.0 * M_PI / 180.0;
  for (const double dx : {0.008, 0.006, 0.004, 0.003, 0.002}) {
    const std::string at = "dx = " + std::to_string(dx * 1e3).substr(0, 3) + " mm";
    const auto s = sph::cases::build_scene<2>(sph::run::load_case(kCase, {"run.dx=" + std::to_string(dx), "geometry.gap=0.02"}));
    std::vector<sph::Vec<2>> dummies;
    double off_lattice = 0;
    for (sph::Index d = 0; d < s.walls.size(); ++d) {
      if (s.walls.body[d] < 0) continue;
      const sph::Vec<2> xi = panel_frame(s, s.walls.x[d], th) / dx - sph::Vec<2>(0.5, 0.5);
      off_lattice = std::max({off_lattice, std::fabs(xi[0] - std::round(xi[0])), std::fabs(xi[1] - std::round(xi[1]))});
      dummies.push_back(panel_frame(s, s.walls.x[d], th));
    }
    SPH_CHECK(log().at_most("body dummies off the panel-frame lattice (i + 1/2, j + 1/2) dx, " + at + " [dx]", off_lattice, 1e-9,
                            "the body is the panel-aligned lattice (round-off of the rotation only)"));
    for (const char* name : {"P1", "P2", "P3", "P4", "P5"}) {
      const sph::Vec<2> p = panel_frame(s, point(s, name), th);
      double d_inf = 1e9;
      for (const auto& w : dummies) d_inf = std::min(d_inf, std::max(std::fabs(p[0] - w[0]), std::fabs(p[1] - w[1])));
      SPH_CHECK(log().near(std::string("probe ") + name + " to the nearest body dummy (max norm) / dx, " + at, d_inf / dx, 0.5, 1e-9,
                           "on the lattice panel's surface: half a spacing outside the outermost dummies"));
    }
  }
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
                          "a bad panel gets one message naming the key; got: " + (msg.empty() ? "accepted" : msg)));
  }
  // The thickness rule applies to the panel built (whole dx), not the nominal one. At dx = 8 mm, h = 1.1 dx: 3h = 26.4 mm;
  // 27.5 mm passes nominally but becomes 3 dx = 24 mm on the lattice (rejected). At h = 1.2 dx (3h = 28.8 mm), 28.5 mm
  // fails nominally but becomes 4 dx = 32 mm (accepted).
  const std::string thin = rejection({"run.dx=0.008", "numerics.h_over_dx=1.1", "geometry.panel_thickness=0.0275"});
  SPH_CHECK(log().holds("rejects a panel 27.5 mm thick that is 24 mm < 3h = 26.4 mm on the 8 mm lattice, naming geometry.panel_thickness",
                        thin.find("geometry.panel_thickness") != std::string::npos && thin.find("0.024") != std::string::npos,
                        "the check must use the lattice thickness; got: " + (thin.empty() ? "accepted" : thin)));
  const std::string thick = rejection({"run.dx=0.008", "numerics.h_over_dx=1.2", "geometry.panel_thickness=0.0285"});
  SPH_CHECK(log().holds("accepts a panel 28.5 mm thick that is 32 mm >= 3h = 28.8 mm on the 8 mm lattice", thick.empty(),
                        "got: " + thick));
}
