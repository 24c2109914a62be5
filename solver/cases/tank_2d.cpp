//! \file tank_2d.cpp
//! \brief tank_2d: a rectangular tank [0, width] x [0, top] with Adami dummy walls (wall_layers, >= 3h thick), water to
//! water_depth H and optionally air above it to H + air_depth under a lid. Hydrostatic initial state (method.md §10.3),
//! exact for the compressible EOS: dp/dz = rho(p) g_eff per phase, rho from the inverse EOS (Eq. 10), mass rho dx^2.
//! The walls may move with a constant acceleration a (g_eff = |g_y| + a_y): the (g - a) test of method.md §4.1.
#include <cmath>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::cases {

Scene<2> build_tank_2d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real width = r.real("width", std::nullopt, 0.0, 1e4, true);
  const Real H = r.real("water_depth", std::nullopt, 0.0, 1e4, true);
  const Real Ha = r.real("air_depth", 0.0, 0.0, 1e4);
  const bool lid = r.boolean("lid", Ha > 0.0);
  const Real top = r.real("wall_height", H + Ha, H + Ha, 1e4);
  const int layers = static_cast<int>(r.integer("wall_layers", default_wall_layers(spec), 1, 100));
  const std::vector<Real> acc = r.reals("acceleration", std::vector<Real>{0.0, 0.0}, 2, -1e4, 1e4);
  const std::string water = r.string("water_phase", spec.phases[0].name);
  const std::string air = r.string("air_phase", spec.phases.size() > 1 ? spec.phases[1].name : std::string());
  r.finish();
  const int k_w = spec.phase_index(water, "geometry.water_phase");
  const int k_a = Ha > 0.0 ? spec.phase_index(air, "geometry.air_phase") : -1;
  if (Ha > 0.0 && k_a == k_w) throw InputError("geometry.air_phase must differ from geometry.water_phase");
  if (Ha > 0.0 && !lid) throw InputError("geometry.lid = false with air_depth > 0: the air needs a closed tank");
  const Real dx = spec.run.dx;
  const Real g_eff = -spec.gravity[1] + acc[1];  // effective gravity in the tank frame [m/s^2]
  const eos::Tait eos_w = spec.eos(k_w);
  const eos::Tait eos_a = spec.eos(k_a >= 0 ? k_a : k_w);
  const Real p_interface = k_a >= 0 ? eos_a.hydrostatic_pressure(0.0, Ha, g_eff) : 0.0;

  Scene<2> s;
  const long nx = static_cast<long>(std::floor(width / dx + 1e-9));
  const long ny_w = static_cast<long>(std::floor(H / dx + 1e-9));
  const long ny_a = static_cast<long>(std::floor(Ha / dx + 1e-9));
  for (long j = 0; j < ny_w + ny_a; ++j)
    for (long i = 0; i < nx; ++i) {
      const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      const bool is_water = j < ny_w;
      const int k = is_water ? k_w : k_a;
      const Real p = is_water ? eos_w.hydrostatic_pressure(p_interface, H - x[1], g_eff)
                              : eos_a.hydrostatic_pressure(0.0, H + Ha - x[1], g_eff);
      const Real rho = (is_water ? eos_w : eos_a).density(p);
      s.fluid.add(x, Vec<2>::Zero(), rho, rho * dx * dx, k);
    }
  // walls: bottom (full width incl. corners), sides up to `top`, lid when closed
  s.walls.motions.resize(2);
  s.walls.motions[1].a0 = Vec<2>(acc[0], acc[1]);
  const int group = (acc[0] != 0.0 || acc[1] != 0.0) ? 1 : 0;
  const long ny_top = static_cast<long>(std::floor(top / dx + 1e-9));
  for (int k = 0; k < layers; ++k) {
    for (long i = -layers; i < nx + layers; ++i) {
      s.walls.add(Vec<2>((i + 0.5) * dx, -(k + 0.5) * dx), group);
      if (lid) s.walls.add(Vec<2>((i + 0.5) * dx, (ny_top + k + 0.5) * dx), group);
    }
    for (long j = 0; j < ny_top; ++j) {
      s.walls.add(Vec<2>(-(k + 0.5) * dx, (j + 0.5) * dx), group);
      s.walls.add(Vec<2>((nx + k + 0.5) * dx, (j + 0.5) * dx), group);
    }
  }
  s.walls.volume = dx * dx;
  return s;
}

}  // namespace sph::cases
