//! \file tube_1d.cpp
//! \brief 1D builders. shock_tube_1d: a Riemann problem, left and right states (phase, rho, u) on
//! either side of x_interface, particles at x_interface -+ (i + 1/2) dx, mass rho dx, free ends (the
//! case file makes the tube long enough that end effects never reach the sampled window).
//! piston_1d: fluid at rest on [x_min, x_max] pushed by a wall of dummy layers left of x_min moving
//! at piston_velocity (method.md §8.2 "piston" = the symmetric Riemann problem).
#include <cmath>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::cases {

namespace {
struct SideState {
  int phase;
  Real rho;
  Real u;
};
SideState read_side(io::TableReader& r, const std::string& key, const run::CaseSpec& spec) {
  const toml::table* t = r.table(key, true);
  io::TableReader s(*t, r.path(key), r.key_log());
  SideState out;
  out.phase = spec.phase_index(s.string("phase", spec.phases[0].name), s.path("phase"));
  out.rho = s.real("rho", std::nullopt, 0.0, 1e5, true);
  out.u = s.real("u", 0.0, -1e4, 1e4);
  s.finish();
  return out;
}
}  // namespace

Scene<1> build_shock_tube_1d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real x_i = r.real("x_interface", 0.0, -1e6, 1e6);
  const Real x_min = r.real("x_min", std::nullopt, -1e6, 1e6);
  const Real x_max = r.real("x_max", std::nullopt, -1e6, 1e6);
  const SideState L = read_side(r, "left", spec), R = read_side(r, "right", spec);
  r.finish();
  if (!(x_min < x_i && x_i < x_max)) throw InputError("geometry: need x_min < x_interface < x_max");
  const Real dx = spec.run.dx;
  Scene<1> s;
  const long nL = static_cast<long>(std::floor((x_i - x_min) / dx + 1e-9));
  const long nR = static_cast<long>(std::floor((x_max - x_i) / dx + 1e-9));
  for (long i = nL - 1; i >= 0; --i)
    s.fluid.add(Vec<1>(x_i - (i + 0.5) * dx), Vec<1>(L.u), L.rho, L.rho * dx, L.phase);
  for (long i = 0; i < nR; ++i) s.fluid.add(Vec<1>(x_i + (i + 0.5) * dx), Vec<1>(R.u), R.rho, R.rho * dx, R.phase);
  s.walls.volume = dx;
  return s;
}

Scene<1> build_piston_1d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real x_min = r.real("x_min", std::nullopt, -1e6, 1e6);
  const Real x_max = r.real("x_max", std::nullopt, -1e6, 1e6);
  const int phase = spec.phase_index(r.string("phase", spec.phases[0].name), "geometry.phase");
  const Real rho = r.real("rho", spec.phases[static_cast<std::size_t>(phase)].rho0, 0.0, 1e5, true);
  const Real U = r.real("piston_velocity", std::nullopt, -1e4, 1e4);
  const int layers = static_cast<int>(r.integer("wall_layers", default_wall_layers(spec), 1, 100));
  r.finish();
  if (!(x_min < x_max)) throw InputError("geometry: need x_min < x_max");
  const Real dx = spec.run.dx;
  Scene<1> s;
  const long n = static_cast<long>(std::floor((x_max - x_min) / dx + 1e-9));
  for (long i = 0; i < n; ++i) s.fluid.add(Vec<1>(x_min + (i + 0.5) * dx), Vec<1>(0.0), rho, rho * dx, phase);
  s.walls.motions.resize(2);
  s.walls.motions[1].v0 = Vec<1>(U);
  for (int k = 0; k < layers; ++k) s.walls.add(Vec<1>(x_min - (k + 0.5) * dx), 1);
  s.walls.volume = dx;
  return s;
}

}  // namespace sph::cases
