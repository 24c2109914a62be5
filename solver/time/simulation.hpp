//! \file simulation.hpp
//! \brief Simulation<D>: the multiphase Riemann-SPH state and its step, predictor-corrector (explicit midpoint, method.md
//! §6): F^n at (t, phi^n); phi^{n+1/2} = phi^n + dt/2 F^n; F^{n+1/2}; phi^{n+1} = phi^n + dt F^{n+1/2}, for rho, u, r.
//! Time step: paper Eq. 8, dt = CFL h / (c_max + |u|_max), also <= 0.25 sqrt(h/|g|) (method.md §3.2). The cell list is
//! rebuilt (particles reordered by cell) once per step, for searches within 3h plus a skin of CFL*h (at least 0.25 h): a
//! visit starts from the current position, so only the neighbour's own displacement must stay below the skin.
#pragma once

#include <vector>

#include "bodies/rigid_body.hpp"
#include "eos/tait.hpp"
#include "kernels/gaussian.hpp"
#include "neighbors/cell_list.hpp"
#include "particles/particles.hpp"
#include "physics/free_surface.hpp"
#include "physics/riemann_sph.hpp"
#include "physics/shifting.hpp"
#include "run/case_spec.hpp"

namespace sph {

template <int D>
struct Scene {
  Fluid<D> fluid;
  Walls<D> walls;
  std::vector<RigidBody<D>> bodies;  //!< body k owns the dummies with walls.body == k
  //! Named points a builder defines at t = 0 (probe positions on a body surface: [[probe]] at = name) [m].
  std::vector<std::pair<std::string, Vec<D>>> points;
};

//! Wall-clock seconds spent per phase of the step.
struct StepTimers {
  double neighbours = 0, walls = 0, rates = 0, bodies = 0, update = 0, shifting = 0;
};

template <int D>
class Simulation {
 public:
  Simulation(const run::CaseSpec& spec, Scene<D> scene);

  //! Restores the time-dependent state written by a checkpoint (io/checkpoint.hpp): the particle arrays
  //! in their stored order, the bodies' state, t, step, dt. The continued run is bit-identical.
  void restore(Fluid<D> fluid, Walls<D> walls, std::vector<RigidBody<D>> bodies, Real t, long step, Real dt);
  bool walls_sorted() const { return walls_sorted_; }

  //! One predictor-corrector step; throws RunError on NaN, a particle leaving the domain, dt < dt_min or a
  //! body going into a wall (a body dummy closer than dx/2 to a wall dummy).
  void step();
  //! The time step Eq. 8 would take now (or numerics.dt_fixed), clipped to land on t_end.
  Real next_dt() const;

  Real time() const { return t_; }
  long step_count() const { return step_; }
  Real last_dt() const { return dt_; }
  Real h() const { return h_; }
  const Fluid<D>& fluid() const { return fluid_; }
  const Walls<D>& walls() const { return walls_; }
  const std::vector<RigidBody<D>>& bodies() const { return bodies_; }
  const std::vector<eos::Tait>& eos() const { return eos_; }
  const kernels::Gaussian<D>& kernel() const { return W_; }
  const CellList<D>& fluid_cells() const { return fluid_cells_; }
  const run::CaseSpec& spec() const { return spec_; }
  const StepTimers& timers() const { return timers_; }
  //! The free-surface classes and normals of the last shifting pass (empty when shifting is off), in the
  //! current particle order; detect_surface() re-sorts the particles by cell and recomputes them for the
  //! current positions, grad_C included (after a step grad_C is empty: its buffer is the shifting's scratch).
  //! A step classifies in its first rate sweep, at phi^n (simulation.cpp); after a step div_r is empty too.
  const physics::SurfaceField<D>& surface() const { return surface_; }
  void detect_surface();
  //! Largest shift |delta r| of the last step [m] (0 when shifting is off).
  Real last_max_shift() const { return last_shift_; }
  Vec<D> gravity(Real t) const;
  //! Total mass [kg] and linear momentum [kg m/s] of the fluid (per unit depth^(3-D)).
  Real total_mass() const;
  Vec<D> total_momentum() const;

 private:
  void rebuild_neighbours();
  void update_eos();
  //! The rates at time t; with `detect` the same sweep classifies the free surface into surface_ (grad C into
  //! surface_.grad_C, which must be a buffer of its own: borrow_scratch_for_grad_C).
  //! With `shift_div` (the corrector's sweep, mass-consistent shifting) it also forms div(delta r) (riemann_sph.hpp).
  void compute_rates(Real t, std::vector<Real>& drho, std::vector<Vec<D>>& du, bool detect = false,
                     const physics::ShiftDivergence* shift_div = nullptr);
  void place_body_dummies();
  void reduce_body_loads(Real t);
  void check_health(const char* where) const;
  //! "" or a message naming the first body dummy closer than dx/2 to a dummy of a wall or another body.
  std::string body_wall_overlap() const;
  physics::ShiftingParams shifting_params() const;
  void form_heavy_shifts();
  void apply_shifting();
  void borrow_scratch_for_grad_C();
  void return_scratch();
  void classify_surface();
  physics::FreeSurfaceParams surface_params() const;

  run::CaseSpec spec_;
  physics::DummyPressure dummy_rule_;  //!< numerics.dummy_pressure, decided once
  bool well_balanced_;    //!< numerics.u_star_dp == "hydrostatic", decided once
  bool renormalised_;     //!< numerics.u_star_dp == "renormalised", decided once
  bool dp_dissipative_;   //!< numerics.u_star_dp_limit == "dissipative", decided once
  Fluid<D> fluid_;
  Walls<D> walls_;
  std::vector<RigidBody<D>> bodies_, bodies0_;
  std::vector<Vec<D>> body_force_, body_centres_;
  std::vector<Angular<D>> body_torque_;
  std::vector<Vec<D>> grad_p_;  //!< renormalised pressure gradients (numerics.u_star_dp = "renormalised" only)
  physics::RateScratch rate_scratch_;  //!< V = m/rho and sqrt(rho) per particle and evaluation (riemann_sph.hpp)
  std::vector<eos::Tait> eos_;
  Real h_;
  kernels::Gaussian<D> W_;
  Vec<D> domain_lo_, domain_hi_;
  CellList<D> fluid_cells_, wall_cells_;
  bool walls_move_ = false;
  bool walls_sorted_ = false;
  Real t_ = 0, dt_ = 0;
  long step_ = 0;
  // Memory per particle is to be kept low: u0_, rho0_ hold u^n, rho^n only from the copy after the first rate
  // evaluation to the corrector (x^n is not kept: the corrector forms it from x^{n+1/2}); until that copy, they
  // are the scratch of the reordering, and vec_scratch_ is that of the reordering and of grad C (then the
  // shifts). One set of rates serves both stages (F^n is dead once the predictor has used it).
  std::vector<Real> rho0_, drho_;
  std::vector<Vec<D>> vec_scratch_, u0_, du_;
  // the walls' own (small) scratch: through a shared one, fluid-sized buffers moved into the wall arrays
  std::vector<Vec<D>> wall_scratch_vec_;
  std::vector<Real> wall_scratch_real_;
  std::vector<int> wall_scratch_int_;
  std::vector<Index> wall_scratch_index_;
  physics::SurfaceField<D> surface_;
  std::vector<Real> div_shift_;  //!< div(delta r) of the step's heavy shifts (the buffer of surface_.div_r, form_heavy_shifts)
  Real last_shift_ = 0;
  StepTimers timers_;
};

}  // namespace sph
