//! \file flat_plate_2d.cpp
//! \brief flat_plate_2d (cases.md §A, Ma et al. 2016): a tank [0, tank_width] of water depth H with Adami dummy walls,
//! optionally air above it up to H + air_height under a lid, and a flat plate l x t_p (a block of dummies, rigid body
//! [[body]] plate_body) centred in the tank, its bottom `gap` above the water. Water and air hydrostatic (exact for the
//! Tait EOS); mass, locks and velocity from the [[body]] table, inertia by default that of the block, M (l^2 + t_p^2)/12.
#include <cmath>

#include "cases/builders.hpp"
#include "cases/tank_fill.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::cases {

Scene<2> build_flat_plate_2d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real dx = spec.run.dx;
  const int layers_default = default_wall_layers(spec);
  const Real W = r.real("tank_width", std::nullopt, 0.0, 1e3, true);
  const Real H = r.real("water_depth", std::nullopt, 0.0, 1e3, true);
  const Real Ha = r.real("air_height", 0.0, 0.0, 1e3);
  const Real l = r.real("plate_length", std::nullopt, 0.0, 1e3, true);
  const Real t_p = r.real("plate_thickness", 2.0 * layers_default * dx, 0.0, 1e3, true);
  const Real gap = r.real("gap", std::nullopt, -1e3, 1e3);  // < 0: the plate starts (partly) submerged
  const Real wall_top = r.real("wall_height", H + Ha, 0.0, 1e3);
  const int layers = static_cast<int>(r.integer("wall_layers", layers_default, 1, 100));
  const std::string body_name = r.string("plate_body", spec.bodies.empty() ? std::string("plate") : spec.bodies[0].name);
  const std::string water = r.string("water_phase", spec.phases[0].name);
  const std::string air = r.string("air_phase", spec.phases.size() > 1 ? spec.phases[1].name : std::string());
  r.finish();
  if (spec.bodies.size() != 1)
    throw InputError("flat_plate_2d needs exactly one [[body]] (the plate); the case declares " + std::to_string(spec.bodies.size()));
  const int k_body = spec.body_index(body_name, "geometry.plate_body");
  const int k_w = spec.phase_index(water, "geometry.water_phase");
  const int k_a = Ha > 0.0 ? spec.phase_index(air, "geometry.air_phase") : -1;
  if (l > W) throw InputError("geometry.plate_length must not exceed geometry.tank_width");
  require_two_supports_thick(spec, t_p, "geometry.plate_thickness");
  if (Ha > 0.0 && H + gap + t_p > H + Ha - 3.0 * dx)
    throw InputError("geometry: the plate (gap + thickness) does not fit under the lid (air_height too small)");

  // the plate block on the particle lattice: columns i0..i0+nl-1, rows from the plate bottom y_b
  const long nx = static_cast<long>(std::floor(W / dx + 1e-9));
  const long nl = static_cast<long>(std::floor(l / dx + 1e-9));
  const long i0 = (nx - nl) / 2;
  const long n_gap = static_cast<long>(std::floor(gap / dx + 1e-9));
  if (gap < 0.0 && -gap > H) throw InputError("geometry.gap = " + std::to_string(gap) + " m puts the plate below the tank floor (allowed: gap > -water_depth)");
  const long ny_w = static_cast<long>(std::floor(H / dx + 1e-9));
  const long ny_p = static_cast<long>(std::ceil(t_p / dx - 1e-9));
  const long j_b = ny_w + n_gap;  // first plate row
  auto in_plate = [&](long i, long j) { return i >= i0 && i < i0 + nl && j >= j_b && j < j_b + ny_p; };

  Scene<2> s;
  fill_tank_2d(s, spec, Tank2D{W, H, Ha, wall_top, layers, k_w, k_a}, [&](const Vec<2>& x) {
    return in_plate(static_cast<long>(std::floor(x[0] / dx)), static_cast<long>(std::floor(x[1] / dx)));
  });
  // the plate: rigid body dummies, centre at the block centre
  const Vec<2> centre((i0 + 0.5 * nl) * dx, (j_b + 0.5 * ny_p) * dx);
  RigidBody<2> body = make_body<2>(spec, k_body, centre);
  if (body.inertia <= 0.0) body.inertia = body.mass * (nl * dx * nl * dx + ny_p * dx * ny_p * dx) / 12.0;
  for (long j = j_b; j < j_b + ny_p; ++j)
    for (long i = i0; i < i0 + nl; ++i) {
      const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      s.walls.add(x, 0, k_body, x - centre);
    }
  s.bodies.resize(spec.bodies.size());
  s.bodies[static_cast<std::size_t>(k_body)] = body;
  s.walls.volume = dx * dx;
  // the impact-time origin (summary.json): the bottom face's centre reaching the still-water level
  s.points.emplace_back("lowest", Vec<2>(centre[0], j_b * dx));
  s.points.emplace_back("water_level", Vec<2>(centre[0], ny_w * dx));
  return s;
}

}  // namespace sph::cases
