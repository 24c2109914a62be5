//! \file tank_fill.hpp
//! \brief The closed (or open) 2D tank shared by the body builders (flat_plate_2d, panel_2d): water on
//! the lattice (i + 1/2, j + 1/2) dx of [0, W] x [0, H], air above it to H + Ha when k_a >= 0, both
//! hydrostatic (exact for the Tait EOS: method.md §10.3), lattice points where skip(x) holds left out
//! (the body); Adami walls `layers` deep: the floor, the sides up to the top, a lid when there is air.
#pragma once

#include <cmath>
#include <functional>

#include "run/case_spec.hpp"
#include "time/simulation.hpp"

namespace sph::cases {

struct Tank2D {
  Real W = 0, H = 0, Ha = 0;  //!< width, water depth, air height (0: no air) [m]
  Real wall_top = 0;          //!< side-wall height without air [m]
  int layers = 0;             //!< dummy layers
  int k_w = 0, k_a = -1;      //!< phase indices (k_a < 0: no air)
};

inline void fill_tank_2d(Scene<2>& s, const run::CaseSpec& spec, const Tank2D& t, const std::function<bool(const Vec<2>&)>& skip) {
  const Real dx = spec.run.dx;
  const Real g_eff = -spec.gravity[1];
  const eos::Tait eos_w = spec.eos(t.k_w);
  const eos::Tait eos_a = spec.eos(t.k_a >= 0 ? t.k_a : t.k_w);
  const Real p_interface = t.k_a >= 0 ? eos_a.hydrostatic_pressure(0.0, t.Ha, g_eff) : 0.0;
  const long nx = static_cast<long>(std::floor(t.W / dx + 1e-9));
  const long ny_w = static_cast<long>(std::floor(t.H / dx + 1e-9));
  const long ny_top = static_cast<long>(std::floor((t.k_a >= 0 ? t.H + t.Ha : t.wall_top) / dx + 1e-9));
  for (long j = 0; j < (t.k_a >= 0 ? ny_top : ny_w); ++j)
    for (long i = 0; i < nx; ++i) {
      const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      if (skip(x)) continue;
      const bool is_water = j < ny_w;
      const Real p = is_water ? eos_w.hydrostatic_pressure(p_interface, t.H - x[1], g_eff)
                              : eos_a.hydrostatic_pressure(0.0, t.H + t.Ha - x[1], g_eff);
      const Real rho = (is_water ? eos_w : eos_a).density(p);
      s.fluid.add(x, Vec<2>::Zero(), rho, rho * dx * dx, is_water ? t.k_w : t.k_a);
    }
  s.walls.motions.resize(std::max<std::size_t>(s.walls.motions.size(), 1));
  for (int k = 0; k < t.layers; ++k) {
    for (long i = -t.layers; i < nx + t.layers; ++i) {
      s.walls.add(Vec<2>((i + 0.5) * dx, -(k + 0.5) * dx), 0);
      if (t.k_a >= 0) s.walls.add(Vec<2>((i + 0.5) * dx, (ny_top + k + 0.5) * dx), 0);
    }
    for (long j = 0; j < ny_top; ++j) {
      s.walls.add(Vec<2>(-(k + 0.5) * dx, (j + 0.5) * dx), 0);
      s.walls.add(Vec<2>((nx + k + 0.5) * dx, (j + 0.5) * dx), 0);
    }
  }
}

}  // namespace sph::cases
