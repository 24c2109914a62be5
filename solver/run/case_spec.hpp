//! \file case_spec.hpp
//! \brief CaseSpec: the parsed, validated case file (TOML). Every number of a run comes from here or
//! from a named default written in this file; the builder-specific [geometry] table is read by the
//! builder named in [case] builder. The resolved specification is written next to the results.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "core/types.hpp"
#include "eos/tait.hpp"
#include "io/table_reader.hpp"
#include "riemann/registry.hpp"

namespace sph::run {

struct PhaseSpec {
  std::string name;  //!< e.g. "water", "air"
  Real rho0 = 0;     //!< reference density [kg/m^3]
  Real c0 = 0;       //!< reference sound speed [m/s]
  Real gamma = 0;    //!< Tait exponent (> 1)
};

struct NumericsSpec {
  std::string kernel = "gaussian";  //!< improved Gaussian (Grenier 2009), the only kernel so far
  Real h_over_dx = 1.2;             //!< paper: h = 1.2 dx
  riemann::Choice riemann{riemann::Kind::pvrs_limited, 0.03};  //!< paper Eq. 5, alpha = 0.03
  //! Riemann solver of fluid-wall pairs [U]: "same" (the fluid solver, the paper's scheme everywhere) or
  //! "pvrs" (the full acoustic dissipation at walls: stops fast, low-density air jets from crossing the
  //! dummy layers, but acts as a wall friction on flows along a wall: it delays a dam-break surge).
  std::string wall_riemann = "same";
  //! The pressure-difference term (p_L - p_R - Delta)/(Z_L + Z_R) of Eq. 4's u* [U]: "eq4" (Delta = 0, the paper as
  //! written: at rest it diffuses density wherever the kernel is truncated, and the hydrostatic tank gains
  //! energy until a particle escapes), "hydrostatic" (Delta = rho~ g . (r_b - r_a): zero at rest in the bulk; the
  //! tank's energy still grows slowly) or "renormalised" (Delta = (<grad p>_a + <grad p>_b)/2 . (r_b - r_a) with
  //! renormalised gradients, physics/pressure_gradient.hpp: exact for any linear p, one more neighbour sweep per
  //! evaluation). verification/long_run/README.md has the measurements.
  std::string u_star_dp = "hydrostatic";
  //! Where that term acts [U]: "dissipative" (kept in a pair only where delta = p_L - p_R - Delta has the sign of
  //! p_L - p_R, the pairs in which it removes energy: its energy rate in a fluid pair is -K (p_L - p_R) delta with
  //! K > 0, which the removal of Delta makes sign-indefinite; riemann/face_state.hpp) or "none" (everywhere, as
  //! the paper's Eq. 4). No effect with "eq4" (delta = p_L - p_R) or without gravity and gradients.
  std::string u_star_dp_limit = "dissipative";
  //! Pressure a fluid particle of phase k meets at a wall dummy [U] (physics/wall_dummy.hpp): "all_phases"
  //! (Eq. 9 summed over water and air, method.md §4), "per_phase" (Eq. 9 over phase-k fluid only: a dummy
  //! above the water line no longer extrapolates the water's hydrostatic gradient into the air) or
  //! "per_phase_max" (per_phase, but a light phase meets at least the mean pressure of all fluid neighbours:
  //! air caught against a wall under the surge is held back as the water pushes it; it also drives the air out
  //! of the flat plate's gap, docs/method/choices.md).
  std::string dummy_pressure = "per_phase";
  Real cfl = 0.25;                  //!< paper Eq. 8
  eos::PressureCutoff pressure_cutoff = eos::PressureCutoff::both_phases;  //!< method.md §3.1 [U]
  Real dt_fixed = 0;                //!< > 0: fixed time step [s] (temporal-order studies); 0: Eq. 8
  Real dt_min = 1e-13;              //!< a step below this floor stops the run [s]
  Real gravity_ramp_time = 0;       //!< Adami's ramp of g over this time [s]; 0: none
  Real probe_min_kernel_sum = 0.3;  //!< probe "no data" below this fluid kernel sum (method.md §10.6) [-]
};

//! Particle shifting ([shifting], method.md §7.1-7.2, physics/shifting.hpp).
struct ShiftingSpec {
  //! "none" or "multiphase" (water first with air ignored and the free-surface projection, then air
  //! among all fluid particles: seed Eqs. 14-15). The paper's cases switch it on in their case files.
  std::string model = "none";
  Real coefficient = 2.0;                //!< A_s of seed Eq. 14
  //! "local" (|u_a|, Mokos 2017, DualSPHysics) or "global_max" (the seed's |u|_max) [U]: with global_max the
  //! flat plate's 300-600 m/s air jets set the shift of every particle (to the cap, each step) and the air
  //! cushion collapses (docs/method/choices.md).
  std::string velocity = "local";
  Real max_shift_over_dx = 0.1;          //!< cap |delta r| <= this * dx (DualSPHysics practice) [U]
  //! Density after the shift [U]: "none" (the seed mentions no correction) or "mass_consistent"
  //! (water: rho_a *= 1 - div(delta r)_a: the particle keeps its mass, so its density follows its volume).
  std::string density = "mass_consistent";
};

//! Free-surface detection ([free_surface], method.md §7.3, physics/free_surface.hpp).
struct FreeSurfaceSpec {
  Real div_r_threshold = 0;  //!< div r below this: candidate; default by dimension: 1.5 (2D), 2.4 (3D)
  Real lambda_threshold = 0.75;  //!< lambda_min(M) at or below this: candidate as well (Marrone 2010)
  Real splash_lambda = 0.2;  //!< lambda_min(M) at or below this: splash / isolated (Marrone 2010) [U]
  //! Interior particles closer than this * h to a surface particle are shifted with that particle's
  //! tangential projection [U] (default: the kernel support 3h, where the surface truncates grad C); 0: off.
  Real vicinity_over_h = 3.0;
};

struct RunSpec {
  Real t_end = 0;             //!< end time [s]
  Real dx = 0;                //!< particle spacing [m]
  Real output_interval = 0;   //!< snapshot interval [s]; 0: first and last only
  Real probe_interval = 0;    //!< probe sampling interval [s]; 0: every step
  Real progress_seconds = 5;  //!< wall-clock seconds between progress lines
  long max_steps = 100000000; //!< safety cap on the number of steps
};

struct ProbeSpec {
  std::string name;
  std::vector<Real> position;  //!< D coordinates at t = 0 [m] (empty when `at` is set)
  std::string at;              //!< or: a named point of the builder (Scene::points), e.g. a panel's "P1"
  std::string body;            //!< when set, the probe moves rigidly with this body
  Real diameter = 0;           //!< > 0: the pressure averaged over a sensor face of this diameter [m] (2D: a segment)
  std::vector<Real> normal;    //!< the sensor face's normal at t = 0 (D components; needed when diameter > 0)
};

//! A rigid body ([[body]]): its dummy particles are made by the builder (method.md §5).
struct BodySpec {
  std::string name;
  std::string motion = "free";   //!< "free" (Eq. 12) or "prescribed" (U0 = velocity + acceleration t)
  Real mass = 0;                 //!< [kg] (2D: per metre of depth, kg/m)
  Real inertia = 0;              //!< 2D: I_zz [kg m] about the centre; 0: the builder's uniform body
  std::vector<Real> inertia_3d;  //!< 3D: principal moments [Ixx, Iyy, Izz] [kg m^2] in the body axes (the world axes at t = 0); zeros: the builder's
  std::vector<Real> inertia_products;  //!< 3D: [Ixy, Ixz, Iyz] [kg m^2] (tensor entries, not negated)
  std::vector<Real> angular_velocity;  //!< 3D: initial omega [1/s], world frame
  std::vector<Real> velocity;    //!< initial (or prescribed) centre velocity [m/s]
  std::vector<Real> acceleration;//!< prescribed acceleration [m/s^2]
  std::vector<std::string> lock; //!< locked degrees of freedom: "x", "y", "z", "rotation" (all), 3D also "rx", "ry", "rz"
  Real span = 1.0;               //!< spanwise width [m] that turns 2D loads per metre into totals
};

struct CaseSpec {
  std::string id, builder, title, reference;
  int dim = 2;
  std::vector<PhaseSpec> phases;
  NumericsSpec numerics;
  ShiftingSpec shifting;
  FreeSurfaceSpec free_surface;
  RunSpec run;
  std::vector<Real> gravity;         //!< D components [m/s^2]
  std::vector<Real> domain_min, domain_max;  //!< particles outside stop the run [m]
  std::vector<ProbeSpec> probes;
  std::vector<BodySpec> bodies;
  toml::table geometry;              //!< builder-specific keys, validated by the builder
  std::string source_path;           //!< the case file it was read from
  std::vector<std::string> overrides;//!< the --set assignments applied
  io::KeyLog* key_log = nullptr;     //!< when set, every key the parser and the builder read is noted (slamsph keys)

  //! Index of the phase named `name`; throws InputError naming `key` when absent.
  int phase_index(const std::string& name, const std::string& key) const;
  //! Index of the body named `name`; throws InputError naming `key` when absent.
  int body_index(const std::string& name, const std::string& key) const;
  //! The EOS of phase k with the cut-off option applied (phase 0 is the heavy phase).
  eos::Tait eos(int k) const;
};

//! Reads and validates a case file, applies the --set overrides (in order), fills the defaults.
CaseSpec load_case(const std::string& path, const std::vector<std::string>& overrides, io::KeyLog* log = nullptr);
//! Parses an already-loaded TOML table (used by load_case and by tests); `log` notes every key read.
CaseSpec parse_case(toml::table root, const std::vector<std::string>& overrides, const std::string& source,
                    io::KeyLog* log = nullptr);
//! The fully resolved specification as TOML (defaults included), written as config.resolved.toml.
toml::table to_toml(const CaseSpec& spec);
std::string resolved_text(const CaseSpec& spec);

}  // namespace sph::run
