//! \file dam_break_2d.cpp
//! \brief dam_break_2d: a water column [0, column_width] x [0, column_height] at rest against the
//! left wall of a rectangular tank [0, tank_length] x [0, tank_height] with Adami dummy walls
//! (wall_layers layers, >= 3h thick); optionally air fills the rest of the tank (then a lid closes it).
//! Initial state hydrostatic in each phase, exact for the compressible EOS (Tait::hydrostatic_pressure,
//! method.md §10.3): the column is released at t = 0 (instantaneous gate removal, Martin & Moyce 1952).
#include <cmath>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::cases {

Scene<2> build_dam_break_2d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real L = r.real("tank_length", std::nullopt, 0.0, 1e4, true);
  const Real top = r.real("tank_height", std::nullopt, 0.0, 1e4, true);
  const Real w = r.real("column_width", std::nullopt, 0.0, 1e4, true);
  const Real Hc = r.real("column_height", std::nullopt, 0.0, 1e4, true);
  const int layers = static_cast<int>(r.integer("wall_layers", default_wall_layers(spec), 1, 100));
  const std::string water = r.string("water_phase", spec.phases[0].name);
  const std::string air = r.string("air_phase", std::string());  // "": no air (single phase)
  const bool with_air = !air.empty();
  const bool lid = r.boolean("lid", with_air);
  r.finish();
  if (w > L) throw InputError("geometry.column_width must not exceed geometry.tank_length");
  if (Hc > top) throw InputError("geometry.column_height must not exceed geometry.tank_height");
  const int k_w = spec.phase_index(water, "geometry.water_phase");
  const int k_a = with_air ? spec.phase_index(air, "geometry.air_phase") : -1;
  if (with_air && k_a == k_w) throw InputError("geometry.air_phase must differ from geometry.water_phase");
  if (with_air && !lid) throw InputError("geometry.lid = false with geometry.air_phase set: the air needs a closed tank");
  const Real dx = spec.run.dx;
  const Real g = -spec.gravity[1];  // downward gravity [m/s^2]
  const eos::Tait eos_w = spec.eos(k_w);
  const eos::Tait eos_a = spec.eos(k_a >= 0 ? k_a : k_w);

  const long nx = static_cast<long>(std::floor(L / dx + 1e-9));
  const long ny_top = static_cast<long>(std::floor(top / dx + 1e-9));
  const long nx_c = static_cast<long>(std::floor(w / dx + 1e-9));
  const long ny_c = static_cast<long>(std::floor(Hc / dx + 1e-9));
  if (nx_c < 1 || ny_c < 1) throw InputError("geometry: the water column is thinner than one spacing run.dx");
  const Real H_col = ny_c * dx;  // lattice column height: its free surface [m]
  const Real H_top = ny_top * dx;  // lattice tank height: the lid's inner face [m]
  // air pressure at height y (zero gauge at the lid), continuous across the column's free surface
  auto p_air = [&](Real y) { return with_air ? eos_a.hydrostatic_pressure(0.0, H_top - y, g) : 0.0; };

  Scene<2> s;
  const long ny_fill = with_air ? ny_top : ny_c;
  for (long j = 0; j < ny_fill; ++j)
    for (long i = 0; i < (with_air ? nx : nx_c); ++i) {
      const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      const bool is_water = i < nx_c && j < ny_c;
      const Real p = is_water ? eos_w.hydrostatic_pressure(p_air(H_col), H_col - x[1], g) : p_air(x[1]);
      const Real rho = (is_water ? eos_w : eos_a).density(p);
      s.fluid.add(x, Vec<2>::Zero(), rho, rho * dx * dx, is_water ? k_w : k_a);
    }
  // walls: floor (full length incl. corners), side walls up to the tank height, lid when closed
  for (int k = 0; k < layers; ++k) {
    for (long i = -layers; i < nx + layers; ++i) {
      s.walls.add(Vec<2>((i + 0.5) * dx, -(k + 0.5) * dx), 0);
      if (lid) s.walls.add(Vec<2>((i + 0.5) * dx, (ny_top + k + 0.5) * dx), 0);
    }
    for (long j = 0; j < ny_top; ++j) {
      s.walls.add(Vec<2>(-(k + 0.5) * dx, (j + 0.5) * dx), 0);
      s.walls.add(Vec<2>((nx + k + 0.5) * dx, (j + 0.5) * dx), 0);
    }
  }
  s.walls.motions.resize(1);
  s.walls.volume = dx * dx;
  return s;
}

}  // namespace sph::cases
