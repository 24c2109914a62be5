//! \file simulation.cpp
//! \brief Simulation<D> time stepping (see simulation.hpp): neighbour rebuild with reordering, EOS,
//! dummy pressures (Eq. 9), rates (Eq. 3) with the Riemann solver chosen by name, predictor-corrector,
//! and the health checks that stop a failing run with a diagnostic naming particle, place and time.
#include "time/simulation.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "physics/pressure_gradient.hpp"
#include "physics/riemann_sph.hpp"
#include "physics/shifting.hpp"
#include "physics/wall_dummy.hpp"
#include "riemann/registry.hpp"

namespace sph {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <int D>
Vec<D> to_vec(const std::vector<Real>& v) {
  Vec<D> out;
  for (int d = 0; d < D; ++d) out[d] = v[static_cast<std::size_t>(d)];
  return out;
}
template <int D>
Real cell_side(const run::CaseSpec& s) {
  const Real h = s.numerics.h_over_dx * s.run.dx;
  return kernels::Gaussian<D>::kSupport * h + std::max(s.numerics.cfl, 0.25) * h;
}
template <int D>
Vec<D> grid_lo(const run::CaseSpec& s) {
  return to_vec<D>(s.domain_min) - Vec<D>::Constant(cell_side<D>(s));
}
template <int D>
Vec<D> grid_hi(const run::CaseSpec& s) {
  return to_vec<D>(s.domain_max) + Vec<D>::Constant(cell_side<D>(s));
}
template <int D>
std::string where(const Vec<D>& x) {
  std::ostringstream o;
  o.precision(6);
  o << "(";
  for (int d = 0; d < D; ++d) o << (d ? ", " : "") << x[d];
  o << ") m";
  return o.str();
}
}  // namespace

template <int D>
Simulation<D>::Simulation(const run::CaseSpec& spec, Scene<D> scene)
    : spec_(spec),
      dummy_rule_(physics::dummy_pressure_rule(spec.numerics.dummy_pressure)),
      well_balanced_(spec.numerics.u_star_dp == "hydrostatic"),
      renormalised_(spec.numerics.u_star_dp == "renormalised"),
      dp_dissipative_(spec.numerics.u_star_dp_limit == "dissipative"),
      fluid_(std::move(scene.fluid)),
      walls_(std::move(scene.walls)),
      bodies_(std::move(scene.bodies)),
      h_(spec.numerics.h_over_dx * spec.run.dx),
      W_(h_),
      domain_lo_(to_vec<D>(spec.domain_min)),
      domain_hi_(to_vec<D>(spec.domain_max)),
      fluid_cells_(grid_lo<D>(spec), grid_hi<D>(spec), cell_side<D>(spec)),
      wall_cells_(grid_lo<D>(spec), grid_hi<D>(spec), cell_side<D>(spec)) {
  if (spec.dim != D) throw InputError("case.dimension = " + std::to_string(spec.dim) + " does not match the builder");
  if (fluid_.size() == 0) throw InputError("the case builds no fluid particle (check [geometry])");
  for (std::size_t k = 0; k < spec.phases.size(); ++k) eos_.push_back(spec.eos(static_cast<int>(k)));
  for (const auto& m : walls_.motions) walls_move_ = walls_move_ || !m.fixed();
  walls_move_ = walls_move_ || !bodies_.empty();
  if (walls_.motions.empty()) walls_.motions.emplace_back();
  walls_.set_time(0.0);
  for (auto& b : bodies_) {
    if (b.prescribed) b.u_c = b.v0;
    b.set_acceleration(gravity(0.0), 0.0);  // before any fluid force: free fall (or the prescribed a0)
  }
  place_body_dummies();
  for (Index i = 0; i < walls_.size(); ++i)
    for (int d = 0; d < D; ++d)
      if (walls_.x[i][d] < domain_lo_[d] || walls_.x[i][d] > domain_hi_[d])
        throw InputError("a wall dummy particle at " + where<D>(walls_.x[i]) + " lies outside [domain] (domain.min = " +
                         where<D>(domain_lo_) + ", domain.max = " + where<D>(domain_hi_) +
                         "; enlarge domain.min/domain.max to hold the walls)");
  update_eos();
  check_health("initial state");
  if (!bodies_.empty()) {  // a body overlapping a wall (or another body) is bad input, not a failed run
    rebuild_neighbours();  // sorts particles and walls by cell (the first step's re-sort is then the identity)
    const std::string overlap = body_wall_overlap();
    if (!overlap.empty()) throw InputError(overlap + " at t = 0: move the body ([[body]] / [geometry]) clear of the walls");
  }
}

template <int D>
std::string Simulation<D>::body_wall_overlap() const {
  const Real d2 = 0.25 * spec_.run.dx * spec_.run.dx;  // dummies closer than dx/2: the two solids interpenetrate
  for (Index i = 0; i < walls_.size(); ++i) {
    const int k = walls_.body[i];
    if (k < 0) continue;
    Index hit = -1;
    wall_cells_.visit(walls_.x[i], [&](Index j) {
      if (hit < 0 && walls_.body[j] != k && (walls_.x[j] - walls_.x[i]).squaredNorm() < d2) hit = j;
    });
    if (hit < 0) continue;
    std::ostringstream o;
    o.precision(6);
    const int kj = walls_.body[hit];
    o << "body \"" << spec_.bodies[static_cast<std::size_t>(k)].name << "\" overlaps "
      << (kj < 0 ? std::string("a wall") : "body \"" + spec_.bodies[static_cast<std::size_t>(kj)].name + "\"") << ": its dummy particle at "
      << where<D>(walls_.x[i]) << " is " << (walls_.x[hit] - walls_.x[i]).norm() / spec_.run.dx << " dx from the dummy at "
      << where<D>(walls_.x[hit]) << " (closer than dx/2)";
    return o.str();
  }
  return {};
}

template <int D>
void Simulation<D>::restore(Fluid<D> fluid, Walls<D> walls, std::vector<RigidBody<D>> bodies, Real t, long step, Real dt) {
  fluid_ = std::move(fluid);
  walls_ = std::move(walls);
  bodies_ = std::move(bodies);
  t_ = t;
  step_ = step;
  dt_ = dt;
  walls_sorted_ = false;  // re-sort (and rebuild the wall cell list) at the next step: a stable sort of
                          // walls already in cell order is the identity, so the order stays that of the checkpoint
  walls_.set_time(t_);
  place_body_dummies();
  update_eos();
  check_health("restored state");
}

template <int D>
Vec<D> Simulation<D>::gravity(Real t) const {
  const Vec<D> g = to_vec<D>(spec_.gravity);
  const Real td = spec_.numerics.gravity_ramp_time;
  if (td <= 0.0 || t >= td) return g;
  const Real pi = 3.14159265358979323846;
  return 0.5 * (std::sin(pi * (t / td - 0.5)) + 1.0) * g;  // Adami 2012 ramp (method.md §4)
}

template <int D>
void Simulation<D>::update_eos() {
  const Index N = fluid_.n_local;
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < N; ++a) {
    const eos::Tait& e = eos_[static_cast<std::size_t>(fluid_.phase[a])];
    e.state(fluid_.rho[a], fluid_.p[a], fluid_.c[a]);
  }
}

template <int D>
void Simulation<D>::rebuild_neighbours() {
  const auto& order = fluid_cells_.build(fluid_.x);  // vec_scratch_, rho0_, rate_scratch_.V are scratch here (simulation.hpp)
  permute(fluid_.x, order, vec_scratch_);
  permute(fluid_.u, order, vec_scratch_);
  permute(fluid_.rho, order, rho0_);
  permute(fluid_.p, order, rho0_);
  permute(fluid_.c, order, rho0_);
  permute(fluid_.m, order, rho0_);
  permute_through(fluid_.phase, order, rate_scratch_.V);  // dead here: the next rate sweep rebuilds it
  permute_through(fluid_.id, order, rate_scratch_.V);
  if (!walls_sorted_ || walls_move_) {
    const auto& wo = wall_cells_.build(walls_.x);
    permute(walls_.x0, wo, wall_scratch_vec_);
    permute(walls_.x, wo, wall_scratch_vec_);
    permute(walls_.u, wo, wall_scratch_vec_);
    permute(walls_.a, wo, wall_scratch_vec_);
    permute(walls_.p, wo, wall_scratch_real_);
    permute(walls_.kernel_sum, wo, wall_scratch_real_);
    walls_.p_k.clear();
    walls_.rho_k.clear();  // recomputed per phase by the next dummy-pressure sweep
    walls_.c_k.clear();
    permute(walls_.group, wo, wall_scratch_int_);
    permute(walls_.body, wo, wall_scratch_int_);
    permute(walls_.r0, wo, wall_scratch_vec_);
    permute(walls_.id, wo, wall_scratch_index_);
    walls_sorted_ = true;
  }
}

template <int D>
void Simulation<D>::place_body_dummies() {
  if (bodies_.empty()) return;
  for (Index i = 0; i < walls_.size(); ++i) {
    const int k = walls_.body[i];
    if (k < 0) continue;
    const RigidBody<D>& b = bodies_[static_cast<std::size_t>(k)];
    const Vec<D> r = b.rotate(walls_.r0[i]);
    walls_.x[i] = b.x_c + r;
    walls_.u[i] = b.velocity_at(r);
    walls_.a[i] = b.acceleration_at(r);  // lagged: the body acceleration of the last evaluation (method.md §5)
  }
}

template <int D>
void Simulation<D>::reduce_body_loads(Real t) {
  const std::size_t nb = bodies_.size();
  for (std::size_t k = 0; k < nb; ++k) {
    Vec<D> F = Vec<D>::Zero();
    Angular<D> T = angular_zero<D>();
    for (Index a = 0; a < fluid_.n_local; ++a) {  // fixed order: deterministic for any thread count
      F += body_force_[static_cast<std::size_t>(a) * nb + k];
      T += body_torque_[static_cast<std::size_t>(a) * nb + k];
    }
    bodies_[k].force = F;
    bodies_[k].torque = T;
    bodies_[k].set_acceleration(gravity(t), t);
  }
}

template <int D>
void Simulation<D>::compute_rates(Real t, std::vector<Real>& drho, std::vector<Vec<D>>& du, bool detect,
                                  const physics::ShiftDivergence* shift_div) {
  const auto t0 = Clock::now();
  walls_.set_time(t);
  place_body_dummies();
  const Vec<D> g = gravity(t);
  if (walls_.size() > 0) physics::wall_dummy_pressure(walls_, fluid_, fluid_cells_, W_, g, eos_, dummy_rule_);
  const auto t1 = Clock::now();
  drho.resize(fluid_.x.size());
  du.resize(fluid_.x.size());
  body_centres_.clear();
  for (const auto& b : bodies_) body_centres_.push_back(b.x_c);
  body_force_.resize(fluid_.x.size() * bodies_.size());
  body_torque_.resize(body_force_.size());
  const Vec<D>* grad_p = nullptr;
  if (renormalised_) {  // V = m/rho first: the gradient sweep reads it for every neighbour (the rate sweep refills it)
    std::vector<Real>& V = rate_scratch_.V;
    V.resize(fluid_.x.size());
    const Index n = static_cast<Index>(fluid_.x.size());
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < n; ++b) V[static_cast<std::size_t>(b)] = fluid_.m[b] / fluid_.rho[b];
    physics::renormalised_pressure_gradient(fluid_, fluid_cells_, walls_, wall_cells_, static_cast<int>(eos_.size()), W_, g, V, grad_p_);
    grad_p = grad_p_.data();
  }
  const physics::FreeSurfaceParams fs = surface_params();
  const physics::FreeSurfaceParams* det = detect ? &fs : nullptr;
  physics::SurfaceField<D>* out = detect ? &surface_ : nullptr;
  riemann::visit(spec_.numerics.riemann, [&](const auto& solver) {
    if (spec_.numerics.wall_riemann == "pvrs")
      physics::riemann_sph_rates(fluid_, walls_, fluid_cells_, wall_cells_, eos_, W_, solver, riemann::Pvrs{}, g, drho, du,
                                 body_centres_, body_force_, body_torque_, well_balanced_, dp_dissipative_, grad_p, rate_scratch_, det, out, shift_div);
    else
      physics::riemann_sph_rates(fluid_, walls_, fluid_cells_, wall_cells_, eos_, W_, solver, solver, g, drho, du,
                                 body_centres_, body_force_, body_torque_, well_balanced_, dp_dissipative_, grad_p, rate_scratch_, det, out, shift_div);
  });
  if (detect) physics::mark_near_surface(fluid_, fluid_cells_, fs, surface_, rate_scratch_.V);  // V: dead after the sweep
  const auto t2 = Clock::now();
  reduce_body_loads(t);
  timers_.walls += std::chrono::duration<double>(t1 - t0).count();
  timers_.rates += std::chrono::duration<double>(t2 - t1).count();
  timers_.bodies += seconds_since(t2);
}

template <int D>
Real Simulation<D>::next_dt() const {
  Real dt;
  if (spec_.numerics.dt_fixed > 0.0) {
    dt = spec_.numerics.dt_fixed;
  } else {
    Real c_max = 0.0, u2_max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : c_max, u2_max)
    for (Index a = 0; a < fluid_.n_local; ++a) {
      c_max = std::max(c_max, fluid_.c[a]);
      u2_max = std::max(u2_max, fluid_.u[a].squaredNorm());
    }
    for (Index i = 0; i < walls_.size(); ++i) u2_max = std::max(u2_max, walls_.u[i].squaredNorm());
    dt = spec_.numerics.cfl * h_ / (c_max + std::sqrt(u2_max));  // paper Eq. 8
    const Real g = to_vec<D>(spec_.gravity).norm();
    if (g > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h_ / g));
  }
  const Real remaining = spec_.run.t_end - t_;
  if (remaining < dt * (1.0 + 1e-9)) dt = remaining;  // land on t_end exactly
  return dt;
}

template <int D>
void Simulation<D>::step() {
  dt_ = next_dt();
  if (!(dt_ >= spec_.numerics.dt_min) && t_ + dt_ < spec_.run.t_end) {
    std::ostringstream o;
    o << "time step collapsed: dt = " << dt_ << " s < numerics.dt_min = " << spec_.numerics.dt_min << " s at step "
      << step_ << ", t = " << t_ << " s";
    throw RunError(o.str());
  }
  auto t0 = Clock::now();
  return_scratch();  // lent to surface().grad_C by the last step or detect_surface()
  rebuild_neighbours();
  timers_.neighbours += seconds_since(t0);

  const Index N = fluid_.n_local;
  // F^n; with shifting the same sweep classifies the free surface at phi^n (grad C in vec_scratch_: the reordering
  // is done), and the heavy phase's shifts are formed from it at once (in grad C's buffer)
  const bool shifting = spec_.shifting.model != "none" && D >= 2;
  if (shifting) borrow_scratch_for_grad_C();
  compute_rates(t_, drho_, du_, shifting);
  if (shifting) {
    t0 = Clock::now();
    form_heavy_shifts();
    timers_.shifting += seconds_since(t0);
  }
  t0 = Clock::now();
  u0_ = fluid_.u;  // x^n is not kept: the corrector forms it as x^{n+1/2} - dt/2 u^n (to save memory per particle)
  rho0_ = fluid_.rho;
  const Real half = 0.5 * dt_;
  bodies0_ = bodies_;
  for (std::size_t k = 0; k < bodies_.size(); ++k)  // predictor for the bodies (same stages as the fluid)
    bodies_[k].advance(bodies0_[k], bodies0_[k], half);
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < N; ++a) {  // predictor: phi^{n+1/2} = phi^n + dt/2 F^n
    fluid_.x[a] += half * u0_[a];
    fluid_.u[a] = u0_[a] + half * du_[a];
    fluid_.rho[a] = rho0_[a] + half * drho_[a];
  }
  update_eos();
  timers_.update += seconds_since(t0);

  // F^{n+1/2} (over F^n, used up by the predictor); with the mass-consistent shifting the same sweep forms the
  // divergence of the heavy shifts (into div_shift_)
  const physics::ShiftingParams prm = shifting_params();
  const physics::ShiftDivergence sd{surface_.grad_C.empty() ? nullptr : surface_.grad_C[0].data(), 1.0 / prm.rho0_heavy,
                                    div_shift_.data()};
  compute_rates(t_ + half, drho_, du_, false, shifting && prm.mass_consistent ? &sd : nullptr);
  t0 = Clock::now();
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < N; ++a) {  // corrector: phi^{n+1} = phi^n + dt F^{n+1/2}, x^n = x^{n+1/2} - dt/2 u^n
    fluid_.x[a] = (fluid_.x[a] - half * u0_[a]) + dt_ * fluid_.u[a];
    fluid_.u[a] = u0_[a] + dt_ * du_[a];
    fluid_.rho[a] = rho0_[a] + dt_ * drho_[a];
  }
  for (std::size_t k = 0; k < bodies_.size(); ++k) {  // corrector for the bodies: from phi^n with the rates at n + 1/2
    const RigidBody<D> rate = bodies_[k];
    bodies_[k].advance(bodies0_[k], rate, dt_);
  }
  update_eos();
  t_ += dt_;
  ++step_;
  walls_.set_time(t_);
  place_body_dummies();
  timers_.update += seconds_since(t0);
  check_health("after the corrector");
  if (!bodies_.empty()) {
    const std::string overlap = body_wall_overlap();
    if (!overlap.empty()) {
      std::ostringstream o;
      o << "a body went into a wall: " << overlap << ", at step " << step_ << ", t = " << t_ << " s";
      throw RunError(o.str());
    }
  }
  if (shifting) {
    t0 = Clock::now();
    apply_shifting();
    timers_.shifting += seconds_since(t0);
    check_health("after particle shifting");
  }
}

// To save memory per particle, grad C borrows the reordering's scratch vec_scratch_ for the first rate sweep
// (the shifting turns it into the shifts in place), and div(delta r) the buffer of the classification's div r
// (form_heavy_shifts); a step takes both back before it reorders.
template <int D>
void Simulation<D>::borrow_scratch_for_grad_C() {
  if (surface_.grad_C.empty()) surface_.grad_C.swap(vec_scratch_);
}
template <int D>
void Simulation<D>::return_scratch() {
  if (vec_scratch_.empty()) vec_scratch_.swap(surface_.grad_C);
  if (surface_.div_r.empty()) surface_.div_r.swap(div_shift_);
}

template <int D>
void Simulation<D>::detect_surface() {
  return_scratch();             // the reordering's scratch
  rebuild_neighbours();         // a stable re-sort: the identity when called between steps, needed before the first
  borrow_scratch_for_grad_C();  // surface().grad_C stays valid until the next step
  classify_surface();
}

template <int D>
physics::FreeSurfaceParams Simulation<D>::surface_params() const {
  return {spec_.free_surface.div_r_threshold, spec_.free_surface.lambda_threshold, spec_.free_surface.splash_lambda,
          spec_.free_surface.vicinity_over_h * h_};
}

template <int D>
void Simulation<D>::classify_surface() {
  if constexpr (D >= 2)  // V: rebuilt by the next rate sweep
    physics::detect_free_surface(fluid_, walls_, fluid_cells_, wall_cells_, W_, surface_params(), surface_, rate_scratch_.V);
}

template <int D>
physics::ShiftingParams Simulation<D>::shifting_params() const {
  return {spec_.shifting.coefficient, spec_.shifting.velocity == "local", spec_.shifting.max_shift_over_dx * spec_.run.dx,
          spec_.shifting.density == "mass_consistent", spec_.phases[0].rho0};
}

template <int D>
void Simulation<D>::form_heavy_shifts() {
  // The classes, normals and grad C of the first rate sweep (at phi^n), with u^n: grad C, in vec_scratch_'s buffer,
  // becomes the heavy phase's shifts in place; the classification's div r buffer becomes that of div(delta r)
  // (the corrector's sweep fills it): surface().div_r is empty after a step (to save memory per particle)
  if constexpr (D >= 2) {
    physics::heavy_shifts(fluid_, shifting_params(), h_, dt_, surface_, surface_.grad_C);
    div_shift_.swap(surface_.div_r);
    div_shift_.resize(fluid_.x.size());
  }
}

template <int D>
void Simulation<D>::apply_shifting() {
  // The cell lists of this step are still valid: particles moved less than the cells' skin (simulation.hpp).
  if constexpr (D >= 2) {
    const physics::ShiftingParams prm = shifting_params();
    last_shift_ = physics::shift_particles(fluid_, walls_, fluid_cells_, wall_cells_, W_, prm, dt_, surface_.grad_C, div_shift_);
    return_scratch();
    if (prm.mass_consistent) update_eos();
  }
}

template <int D>
void Simulation<D>::check_health(const char* stage) const {
  // a parallel screen first; the (serial) scan below then names the first offending particle in index order
  bool healthy = true;
#pragma omp parallel for schedule(static) reduction(&& : healthy)
  for (Index a = 0; a < fluid_.n_local; ++a) {
    bool ok = std::isfinite(fluid_.rho[a]) && fluid_.rho[a] > 0.0;
    for (int d = 0; d < D; ++d)
      ok = ok && std::isfinite(fluid_.x[a][d]) && std::isfinite(fluid_.u[a][d]) && fluid_.x[a][d] >= domain_lo_[d] &&
           fluid_.x[a][d] <= domain_hi_[d];
    healthy = healthy && ok;
  }
  for (Index a = 0; a < (healthy ? 0 : fluid_.n_local); ++a) {
    bool finite = std::isfinite(fluid_.rho[a]) && fluid_.rho[a] > 0.0;
    bool inside = true;
    for (int d = 0; d < D; ++d) {
      finite = finite && std::isfinite(fluid_.x[a][d]) && std::isfinite(fluid_.u[a][d]);
      inside = inside && fluid_.x[a][d] >= domain_lo_[d] && fluid_.x[a][d] <= domain_hi_[d];
    }
    if (finite && inside) continue;
    std::ostringstream o;
    o.precision(8);
    o << (finite ? "a particle left the domain" : "a non-finite or non-positive field") << " (" << stage
      << "): particle id " << fluid_.id[a] << ", phase \"" << spec_.phases[static_cast<std::size_t>(fluid_.phase[a])].name
      << "\", position " << where<D>(fluid_.x[a]) << ", rho = " << fluid_.rho[a] << " kg/m^3, |u| = " << fluid_.u[a].norm()
      << " m/s, at step " << step_ << ", t = " << t_ << " s";
    throw RunError(o.str());
  }
  for (Index i = 0; i < walls_.size(); ++i)
    for (int d = 0; d < D; ++d)
      if (walls_.x[i][d] < domain_lo_[d] || walls_.x[i][d] > domain_hi_[d]) {
        std::ostringstream o;
        o << "a wall dummy particle left the domain: id " << walls_.id[i] << " at " << where<D>(walls_.x[i]) << ", step "
          << step_ << ", t = " << t_ << " s";
        throw RunError(o.str());
      }
}

template <int D>
Real Simulation<D>::total_mass() const {
  Real m = 0.0;
  for (Index a = 0; a < fluid_.n_local; ++a) m += fluid_.m[a];
  return m;
}

template <int D>
Vec<D> Simulation<D>::total_momentum() const {
  Vec<D> P = Vec<D>::Zero();
  for (Index a = 0; a < fluid_.n_local; ++a) P += fluid_.m[a] * fluid_.u[a];
  return P;
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
