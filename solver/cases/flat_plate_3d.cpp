//! \file flat_plate_3d.cpp
//! \brief flat_plate_3d (cases.md §A in 3D: Ma et al.'s plate is square): a box body (6 DOF) over a tank [0, tank_length]
//! x [0, tank_width] x [0, top] (Adami walls, a lid with air), water to H, optionally air to H + air_height, hydrostatic
//! (method.md §10.3). The plate, plate_length x plate_width x plate_thickness on its own lattice, centred plus
//! plate_offset, tilted by plate_tilt (about x, then y), its lowest point `gap` above the still water; inertia by default
//! a uniform block's. Named points: lowest, water_level (the impact-time origin), bottom_centre (a body-attached probe).
#include <Eigen/Geometry>
#include <cmath>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::cases {

Scene<3> build_flat_plate_3d(const run::CaseSpec& spec) {
  io::TableReader r(spec.geometry, "geometry", spec.key_log);
  const Real dx = spec.run.dx;
  const int layers_default = default_wall_layers(spec);
  const Real L = r.real("tank_length", std::nullopt, 0.0, 1e3, true);
  const Real B = r.real("tank_width", std::nullopt, 0.0, 1e3, true);
  const Real H = r.real("water_depth", std::nullopt, 0.0, 1e3, true);
  const Real Ha = r.real("air_height", 0.0, 0.0, 1e3);
  const Real l = r.real("plate_length", std::nullopt, 0.0, 1e3, true);
  const Real b = r.real("plate_width", l, 0.0, 1e3, true);
  const Real t_p = r.real("plate_thickness", 2.0 * layers_default * dx, 0.0, 1e3, true);
  const Real gap = r.real("gap", std::nullopt, -1e3, 1e3);
  const std::vector<Real> offset = r.reals("plate_offset", std::vector<Real>{0.0, 0.0}, 2, -1e3, 1e3);
  const std::vector<Real> tilt = r.reals("plate_tilt", std::vector<Real>{0.0, 0.0}, 2, -89.0, 89.0);
  const Real wall_top = r.real("wall_height", H + Ha, 0.0, 1e3);
  const int layers = static_cast<int>(r.integer("wall_layers", layers_default, 1, 100));
  const std::string body_name = r.string("plate_body", spec.bodies.empty() ? std::string("plate") : spec.bodies[0].name);
  const std::string water = r.string("water_phase", spec.phases[0].name);
  const std::string air = r.string("air_phase", spec.phases.size() > 1 ? spec.phases[1].name : std::string());
  r.finish();
  if (spec.bodies.size() != 1)
    throw InputError("flat_plate_3d needs exactly one [[body]] (the plate); the case declares " + std::to_string(spec.bodies.size()));
  const int k_body = spec.body_index(body_name, "geometry.plate_body");
  const int k_w = spec.phase_index(water, "geometry.water_phase");
  const int k_a = Ha > 0.0 ? spec.phase_index(air, "geometry.air_phase") : -1;
  if (Ha > 0.0 && k_a == k_w) throw InputError("geometry.air_phase must differ from geometry.water_phase");
  require_two_supports_thick(spec, t_p, "geometry.plate_thickness");
  if (gap < 0.0 && -gap > H)
    throw InputError("geometry.gap = " + std::to_string(gap) + " m puts the plate below the tank floor (allowed: gap > -water_depth)");

  // the plate lattice in its own axes (a block of nl x nb x nt dummies), tilted: about x, then about y
  const long nl = static_cast<long>(std::floor(l / dx + 1e-9)), nb = static_cast<long>(std::floor(b / dx + 1e-9));
  const long nt = static_cast<long>(std::ceil(t_p / dx - 1e-9));
  if (nl < 1 || nb < 1) throw InputError("geometry.plate_length and plate_width must hold at least one particle spacing (dx = " + std::to_string(dx) + " m)");
  const Vec<3> half(0.5 * nl * dx, 0.5 * nb * dx, 0.5 * nt * dx);
  const double deg = std::acos(-1.0) / 180.0;
  const Mat<3> R = (Eigen::AngleAxis<Real>(tilt[1] * deg, Vec<3>::UnitY()) * Eigen::AngleAxis<Real>(tilt[0] * deg, Vec<3>::UnitX()))
                       .toRotationMatrix();
  Real z_low = 0.0;  // the lowest corner below the centre
  for (int c = 0; c < 8; ++c) {
    const Vec<3> corner((c & 1 ? 1 : -1) * half[0], (c & 2 ? 1 : -1) * half[1], (c & 4 ? 1 : -1) * half[2]);
    z_low = std::min(z_low, (R * corner)[2]);
  }
  const long nx = static_cast<long>(std::floor(L / dx + 1e-9)), ny = static_cast<long>(std::floor(B / dx + 1e-9));
  const long nz_w = static_cast<long>(std::floor(H / dx + 1e-9));
  const Real H_lattice = nz_w * dx;  // the still-water level of the lattice
  const Vec<3> centre(0.5 * nx * dx + offset[0], 0.5 * ny * dx + offset[1], H_lattice + gap - z_low);
  for (int c = 0; c < 8; ++c) {  // the plate inside the tank (its walls are 0 .. nx dx, 0 .. ny dx)
    const Vec<3> x = centre + R * Vec<3>((c & 1 ? 1 : -1) * half[0], (c & 2 ? 1 : -1) * half[1], (c & 4 ? 1 : -1) * half[2]);
    if (x[0] < dx || x[0] > nx * dx - dx || x[1] < dx || x[1] > ny * dx - dx)
      throw InputError("geometry: the plate (plate_length, plate_width, plate_offset, plate_tilt) does not fit in the tank (tank_length, tank_width)");
    if (Ha > 0.0 && x[2] > H + Ha - 3.0 * dx)
      throw InputError("geometry: the plate (gap, plate_thickness, plate_tilt) does not fit under the lid (air_height too small)");
  }
  // a lattice point is left out of the fluid when it lies in the plate grown by a quarter spacing
  auto in_plate = [&](const Vec<3>& x) {
    const Vec<3> rb = R.transpose() * (x - centre);
    for (int d = 0; d < 3; ++d)
      if (std::fabs(rb[d]) >= half[d] + 0.25 * dx) return false;
    return true;
  };

  Scene<3> s;
  const Real g_eff = -spec.gravity[2];
  const eos::Tait eos_w = spec.eos(k_w);
  const eos::Tait eos_a = spec.eos(k_a >= 0 ? k_a : k_w);
  const Real p_interface = k_a >= 0 ? eos_a.hydrostatic_pressure(0.0, Ha, g_eff) : 0.0;
  const long nz_top = static_cast<long>(std::floor((k_a >= 0 ? H + Ha : wall_top) / dx + 1e-9));
  for (long k = 0; k < (k_a >= 0 ? nz_top : nz_w); ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const Vec<3> x((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
        if (in_plate(x)) continue;
        const bool is_water = k < nz_w;
        const Real p = is_water ? eos_w.hydrostatic_pressure(p_interface, H - x[2], g_eff)
                                : eos_a.hydrostatic_pressure(0.0, H + Ha - x[2], g_eff);
        const Real rho = (is_water ? eos_w : eos_a).density(p);
        s.fluid.add(x, Vec<3>::Zero(), rho, rho * dx * dx * dx, is_water ? k_w : k_a);
      }
  // walls: the floor (and the lid) over the full footprint incl. corners, the four sides up to the top
  s.walls.motions.resize(1);
  for (long m = 0; m < layers; ++m) {
    for (long j = -layers; j < ny + layers; ++j)
      for (long i = -layers; i < nx + layers; ++i) {
        s.walls.add(Vec<3>((i + 0.5) * dx, (j + 0.5) * dx, -(m + 0.5) * dx), 0);
        if (k_a >= 0) s.walls.add(Vec<3>((i + 0.5) * dx, (j + 0.5) * dx, (nz_top + m + 0.5) * dx), 0);
      }
    for (long k = 0; k < nz_top; ++k) {
      for (long j = -layers; j < ny + layers; ++j) {
        s.walls.add(Vec<3>(-(m + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx), 0);
        s.walls.add(Vec<3>((nx + m + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx), 0);
      }
      for (long i = 0; i < nx; ++i) {
        s.walls.add(Vec<3>((i + 0.5) * dx, -(m + 0.5) * dx, (k + 0.5) * dx), 0);
        s.walls.add(Vec<3>((i + 0.5) * dx, (ny + m + 0.5) * dx, (k + 0.5) * dx), 0);
      }
    }
  }
  // the plate: rigid-body dummies, offsets r0 from the centre at t = 0 (the body axes = the world axes then)
  RigidBody<3> body = make_body<3>(spec, k_body, centre);
  if (body.inertia.isZero(0.0)) {
    const Vec<3> e = 2.0 * half;
    const Mat<3> I_box = Vec<3>(e[1] * e[1] + e[2] * e[2], e[0] * e[0] + e[2] * e[2], e[0] * e[0] + e[1] * e[1]).asDiagonal();
    body.inertia = (body.mass / 12.0) * R * I_box * R.transpose();
  }
  for (long k = 0; k < nt; ++k)
    for (long j = 0; j < nb; ++j)
      for (long i = 0; i < nl; ++i) {
        const Vec<3> r0 = R * (Vec<3>((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx) - half);
        s.walls.add(centre + r0, 0, k_body, r0);
      }
  s.bodies.resize(1);
  s.bodies[static_cast<std::size_t>(k_body)] = body;
  s.walls.volume = dx * dx * dx;
  s.points.emplace_back("lowest", Vec<3>(centre[0], centre[1], centre[2] + z_low));
  s.points.emplace_back("water_level", Vec<3>(centre[0], centre[1], H_lattice));
  s.points.emplace_back("bottom_centre", Vec<3>(centre + R * Vec<3>(0.0, 0.0, -half[2])));
  return s;
}

}  // namespace sph::cases
