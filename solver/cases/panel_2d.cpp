//! \file panel_2d.cpp
//! \brief panel_2d (cases.md §B, §C): a parametric corrugated insulation panel (rigid body: a shell of panel_layers
//! dummies on a lattice aligned with it) falling onto water under air in a closed tank, both hydrostatic as in tank_2d.
//! Panel frame: the face y = 0 from x = 0 to panel_width, chamfered corners, dent k at dent_x[k], dent_width[k] wide,
//! dent_protrusion[k] deep; rotated by deadrise_deg about rotation_centre, `gap` above the water. Named points: the
//! probes probe_names[k] at (probe_x[k], probe_y[k]), left/right_corner, pivot, lowest, bubble_0..3 (the trapped air).
#include <cmath>

#include "cases/builders.hpp"
#include "cases/polygon_2d.hpp"
#include "cases/tank_fill.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::cases {

namespace {

struct Dent {
  Real x, w, e, c;  // centre, width, protrusion, chamfer [m]
};

//! The panel outline in its own frame, counter-clockwise from the top-left corner.
Polygon2 panel_outline(Real W, Real t, Real c, const std::vector<Dent>& dents) {
  Polygon2 p;
  p.v.emplace_back(0.0, t);
  p.v.emplace_back(0.0, c);
  if (c > 0) p.v.emplace_back(c, 0.0);
  for (const Dent& d : dents) {
    const Real l = d.x - 0.5 * d.w, r = d.x + 0.5 * d.w;
    p.v.emplace_back(l, 0.0);
    p.v.emplace_back(l, -d.e + d.c);
    if (d.c > 0) p.v.emplace_back(l + d.c, -d.e);
    if (d.c > 0) p.v.emplace_back(r - d.c, -d.e);
    else p.v.emplace_back(r, -d.e);
    if (d.c > 0) p.v.emplace_back(r, -d.e + d.c);
    p.v.emplace_back(r, 0.0);
  }
  if (c > 0) p.v.emplace_back(W - c, 0.0);
  p.v.emplace_back(W, c);
  p.v.emplace_back(W, t);
  return p;
}

}  // namespace

Scene<2> build_panel_2d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real dx = spec.run.dx;
  const int layers_default = default_wall_layers(spec);
  const Real Wt = r.real("tank_width", std::nullopt, 0.0, 1e3, true);
  const Real H = r.real("water_depth", std::nullopt, 0.0, 1e3, true);
  const Real Ha = r.real("air_height", std::nullopt, 0.0, 1e3, true);
  const int layers = static_cast<int>(r.integer("wall_layers", layers_default, 1, 100));
  const Real Wp = r.real("panel_width", std::nullopt, 0.0, 1e3, true);
  const Real tp = r.real("panel_thickness", std::nullopt, 0.0, 1e3, true);
  const Real cc = r.real("corner_chamfer", 0.0, 0.0, 1e3);
  const std::vector<Real> dxs = r.real_list("dent_x", std::vector<Real>{}, 0.0, 1e3);
  const std::vector<Real> dws = r.real_list("dent_width", std::vector<Real>{}, 0.0, 1e3);
  const std::vector<Real> des = r.real_list("dent_protrusion", std::vector<Real>{}, 0.0, 1e3);
  const std::vector<Real> dcs = r.real_list("dent_chamfer", std::vector<Real>(dxs.size(), 0.0), 0.0, 1e3);
  const std::string centre_name = r.choice("rotation_centre", std::string("left_dent"), {"left_dent", "left_corner", "centre"});
  const Real deadrise = r.real("deadrise_deg", 0.0, -45.0, 45.0) * M_PI / 180.0;
  const Real gap = r.real("gap", std::nullopt, 0.0, 1e3, true);
  const Real x_left = r.real("panel_x", 0.5 * (Wt - Wp), 0.0, 1e3);
  const int shell = static_cast<int>(r.integer("panel_layers", layers_default, 1, 1000));
  const std::vector<std::string> probe_names = r.strings("probe_names", std::vector<std::string>{}, {});
  const std::vector<Real> probe_x = r.real_list("probe_x", std::vector<Real>{}, -1e3, 1e3);
  const std::vector<Real> probe_y = r.real_list("probe_y", std::vector<Real>{}, -1e3, 1e3);
  const std::string body_name = r.string("panel_body", spec.bodies.empty() ? std::string("panel") : spec.bodies[0].name);
  const std::string water = r.string("water_phase", spec.phases[0].name);
  const std::string air = r.string("air_phase", spec.phases.size() > 1 ? spec.phases[1].name : std::string());
  r.finish();

  // validation of the panel description, each message naming its key
  if (spec.bodies.size() != 1)
    throw InputError("panel_2d needs exactly one [[body]] (the panel); the case declares " + std::to_string(spec.bodies.size()));
  const int k_body = spec.body_index(body_name, "geometry.panel_body");
  const int k_w = spec.phase_index(water, "geometry.water_phase");
  const int k_a = spec.phase_index(air, "geometry.air_phase");
  if (k_a == k_w) throw InputError("geometry.air_phase must differ from geometry.water_phase (panel_2d needs air)");
  if (dws.size() != dxs.size() || des.size() != dxs.size() || dcs.size() != dxs.size())
    throw InputError("geometry.dent_x, dent_width, dent_protrusion and dent_chamfer must have the same length (" +
                     std::to_string(dxs.size()) + ", " + std::to_string(dws.size()) + ", " + std::to_string(des.size()) +
                     ", " + std::to_string(dcs.size()) + " given)");
  if (probe_x.size() != probe_names.size() || probe_y.size() != probe_names.size())
    throw InputError("geometry.probe_names, probe_x and probe_y must have the same length");
  if (centre_name == "left_dent" && dxs.empty())
    throw InputError("geometry.rotation_centre = \"left_dent\" needs at least one dent (geometry.dent_x is empty)");
  if (2.0 * cc >= Wp || cc >= tp) throw InputError("geometry.corner_chamfer = " + std::to_string(cc) + " m does not fit the panel");
  std::vector<Dent> nominal;
  for (std::size_t k = 0; k < dxs.size(); ++k) {
    const Dent d{dxs[k], dws[k], des[k], dcs[k]};
    const std::string key = "geometry.dent_x[" + std::to_string(k) + "]";
    if (d.w <= 0 || d.e <= 0) throw InputError("geometry.dent_width and dent_protrusion [" + std::to_string(k) + "] must be > 0");
    if (d.c < 0 || 2.0 * d.c >= d.w || d.c >= d.e)
      throw InputError("geometry.dent_chamfer[" + std::to_string(k) + "] = " + std::to_string(d.c) + " m does not fit the dent");
    if (d.x - 0.5 * d.w < cc || d.x + 0.5 * d.w > Wp - cc)
      throw InputError(key + " = " + std::to_string(d.x) + " m puts the dent outside the flat part of the face [corner_chamfer, panel_width - corner_chamfer]");
    if (k > 0 && d.x - 0.5 * d.w <= nominal.back().x + 0.5 * nominal.back().w)
      throw InputError(key + " = " + std::to_string(d.x) + " m: dents must be ordered left to right and must not overlap");
    nominal.push_back(d);
  }

  // The panel on the particle lattice (as flat_plate_2d; docs/method/choices.md): every axis-aligned edge on a lattice line, so that
  // the dummies, at (i + 1/2, j + 1/2) dx in the panel frame, sit dx/2 inside it and the outline is the one the
  // fluid meets. Widths, depths and chamfers go to the nearest multiple of dx, a dent's left edge to the nearest
  // lattice line of centre - width/2 (ties up); every named point moves with the edges (piecewise linear map).
  const auto snap = [&](Real v) { return std::floor(v / dx + 0.5 + 1e-9) * dx; };
  const auto at_least_dx = [&](Real v, const std::string& key) {
    const Real s = snap(v);
    if (s < dx)
      throw InputError(key + " = " + std::to_string(v) + " m is narrower than half the particle spacing dx = " + std::to_string(dx) +
                       " m: on the lattice it would vanish (allowed: >= dx/2; refine run.dx)");
    return s;
  };
  const Real Wp_l = at_least_dx(Wp, "geometry.panel_width"), tp_l = at_least_dx(tp, "geometry.panel_thickness"), cc_l = snap(cc);
  if (tp_l < 3.0 * spec.numerics.h_over_dx * dx)  // the thickness built, not the nominal one (up to dx/2 thinner)
    throw InputError("geometry.panel_thickness = " + std::to_string(tp) + " m is " + std::to_string(tp_l) +
                     " m on the particle lattice (whole dx = " + std::to_string(dx) + " m), thinner than the kernel support 3h = " +
                     std::to_string(3.0 * spec.numerics.h_over_dx * dx) + " m (allowed: >= 3h after rounding to whole dx)");
  std::vector<Dent> dents;
  std::vector<std::pair<Real, Real>> x_map{{0.0, 0.0}, {Wp, Wp_l}}, y_map{{0.0, 0.0}, {tp, tp_l}};
  if (cc > 0) x_map.insert(x_map.end(), {{cc, cc_l}, {Wp - cc, Wp_l - cc_l}}), y_map.emplace_back(cc, cc_l);
  for (std::size_t k = 0; k < nominal.size(); ++k) {
    const Dent& n = nominal[k];
    const std::string i = "[" + std::to_string(k) + "]";
    const Real w = at_least_dx(n.w, "geometry.dent_width" + i), e = at_least_dx(n.e, "geometry.dent_protrusion" + i);
    const Real l = snap(n.x - 0.5 * w), c = snap(n.c);
    const Dent d{l + 0.5 * w, w, e, c};
    if ((c > 0 && (2.0 * c >= w || c >= e)) || l < cc_l || l + w > Wp_l - cc_l || (k > 0 && l <= dents.back().x + 0.5 * dents.back().w))
      throw InputError("geometry.dent_x" + i + " = " + std::to_string(n.x) + " m: on the particle lattice (dx = " + std::to_string(dx) +
                       " m) the dent becomes [" + std::to_string(l) + ", " + std::to_string(l + w) + "] m, " + std::to_string(e) +
                       " m deep, chamfer " + std::to_string(c) + " m, which touches its neighbour, the panel's corner or its own chamfer (refine run.dx)");
    dents.push_back(d);
    x_map.insert(x_map.end(), {{n.x - 0.5 * n.w, l}, {n.x + 0.5 * n.w, l + w}});
    y_map.emplace_back(-n.e, -e);
    if (n.c > 0) y_map.emplace_back(-n.e + n.c, -e + c);
  }
  std::sort(x_map.begin(), x_map.end());
  std::sort(y_map.begin(), y_map.end());
  const auto moved = [](const std::vector<std::pair<Real, Real>>& m, Real v) {  // nominal -> lattice coordinate (m sorted)
    if (v <= m.front().first) return v + m.front().second - m.front().first;
    if (v >= m.back().first) return v + m.back().second - m.back().first;
    std::size_t b = 1;
    while (m[b].first < v) ++b;
    const auto& [a0, a1] = m[b - 1];
    const auto& [b0, b1] = m[b];
    return b0 - a0 > 0 ? a1 + (v - a0) * (b1 - a1) / (b0 - a0) : b1;
  };
  const Polygon2 local = panel_outline(Wp_l, tp_l, cc_l, dents);
  const Vec<2> c_loc = centre_name == "left_dent" ? Vec<2>(dents[0].x, -dents[0].e)
                       : centre_name == "left_corner" ? Vec<2>(0.0, 0.0)
                                                      : Vec<2>(0.5 * Wp_l, 0.0);
  const Real y_surface = std::floor(H / dx + 1e-9) * dx;
  const Vec<2> c_abs(x_left + c_loc[0], y_surface + gap);
  auto place = [&](const Vec<2>& xi) -> Vec<2> { return rotate_about(xi, c_loc, deadrise) - c_loc + c_abs; };
  Polygon2 placed;
  for (const auto& v : local.v) placed.v.push_back(place(v));
  Real x_lo = 1e30, x_hi = -1e30, y_hi = -1e30;
  for (const auto& v : placed.v) x_lo = std::min(x_lo, v[0]), x_hi = std::max(x_hi, v[0]), y_hi = std::max(y_hi, v[1]);
  if (placed.min_y() <= y_surface + 0.5 * dx)
    throw InputError("geometry.gap = " + std::to_string(gap) + " m: the lowest point of the panel lies " +
                     std::to_string(placed.min_y() - y_surface) + " m above the water, less than dx/2 (raise gap)");
  if (x_lo < 2.0 * dx || x_hi > Wt - 2.0 * dx)
    throw InputError("geometry.panel_x = " + std::to_string(x_left) + " m: the panel does not fit between the tank walls");
  if (y_hi > H + Ha - 4.0 * dx)
    throw InputError("geometry.air_height = " + std::to_string(Ha) + " m: the panel top (" + std::to_string(y_hi) +
                     " m) does not fit under the lid at " + std::to_string(H + Ha) + " m");

  Scene<2> s;
  fill_tank_2d(s, spec, Tank2D{Wt, H, Ha, H + Ha, layers, k_w, k_a},
               [&](const Vec<2>& x) { return placed.inside(x) || placed.distance(x) < 0.5 * dx; });
  // the panel: lattice aligned with its face; a shell `shell` dx deep, inertia of the solid section
  const Vec<2> centre = placed.centroid();
  std::vector<Vec<2>> solid;
  Real e_max = 0;
  for (const Dent& d : dents) e_max = std::max(e_max, d.e);
  const long i_hi = std::lround(Wp_l / dx), j_lo = -std::lround(e_max / dx), j_hi = std::lround(tp_l / dx);
  for (long j = j_lo; j < j_hi; ++j)
    for (long i = 0; i < i_hi; ++i) {
      const Vec<2> xi((i + 0.5) * dx, (j + 0.5) * dx);
      if (!local.inside(xi)) continue;
      const Vec<2> x = place(xi);
      solid.push_back(x);
      if (local.distance(xi) <= shell * dx) s.walls.add(x, 0, k_body, x - centre);
    }
  RigidBody<2> body = make_body<2>(spec, k_body, centre);
  if (body.inertia <= 0.0) {
    Real I = 0;
    for (const auto& x : solid) I += (x - centre).squaredNorm();
    body.inertia = body.mass * I / static_cast<Real>(solid.size());
  }
  s.bodies.resize(1);
  s.bodies[static_cast<std::size_t>(k_body)] = body;
  s.walls.volume = dx * dx;

  // named points
  for (std::size_t k = 0; k < probe_names.size(); ++k) {
    const Vec<2> xi(moved(x_map, probe_x[k]), moved(y_map, probe_y[k]));
    if (local.inside(xi) && local.distance(xi) > 1e-9)
      throw InputError("geometry.probe_x/probe_y[" + std::to_string(k) + "] (" + probe_names[k] +
                       ") lies inside the panel: a probe sits on the face or in the fluid");
    s.points.emplace_back(probe_names[k], place(xi));
  }
  s.points.emplace_back("left_corner", place(Vec<2>(0.0, 0.0)));
  s.points.emplace_back("right_corner", place(Vec<2>(Wp_l, 0.0)));
  s.points.emplace_back("pivot", c_abs);
  Vec<2> lowest = placed.v[0];
  for (const auto& v : placed.v)
    if (v[1] < lowest[1]) lowest = v;
  s.points.emplace_back("lowest", lowest);
  s.points.emplace_back("water_level", Vec<2>(lowest[0], y_surface));
  if (dents.size() >= 2) {
    const Real a = dents[0].x + 0.5 * dents[0].w, b = dents[1].x - 0.5 * dents[1].w;
    const Real e = std::min(dents[0].e, dents[1].e);
    s.points.emplace_back("bubble_0", place(Vec<2>(a, 0.0)));
    s.points.emplace_back("bubble_1", place(Vec<2>(a, -e)));
    s.points.emplace_back("bubble_2", place(Vec<2>(b, -e)));
    s.points.emplace_back("bubble_3", place(Vec<2>(b, 0.0)));
  }
  return s;
}

}  // namespace sph::cases
