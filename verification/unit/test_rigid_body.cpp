//! \file test_rigid_body.cpp
//! \brief Unit tests of the rigid body alone (bodies/rigid_body.hpp, method.md §5), integrated with the
//! engine's explicit-midpoint stages: the torque-free symmetric top against its exact body-frame precession, a constant
//! torque about a principal axis (3D = 2D), Eq. 11's dummy velocity and acceleration against finite differences of the
//! rigid motion, the rotation locks, the checkpoint state round trip.
#define BOOST_TEST_MODULE rigid_body
#include "unit/test_support.hpp"

#include <cmath>
#include <vector>

#include "bodies/rigid_body.hpp"

namespace {

using sph::Real;
using sph::RigidBody;
using sph::Vec;
using sph::test::log;

//! One explicit-midpoint step of a body under zero fluid load and zero gravity (Simulation::step's order).
template <int D>
void midpoint_step(RigidBody<D>& b, Real dt) {
  const Vec<D> g = Vec<D>::Zero();
  const RigidBody<D> b0 = b;
  b.advance(b0, b0, 0.5 * dt);
  b.set_acceleration(g, 0.0);  // rates at n + 1/2 (force and torque held)
  const RigidBody<D> rate = b;
  b.advance(b0, rate, dt);
  b.set_acceleration(g, 0.0);
}

//! The torque-free symmetric top I = diag(I1, I1, I3), omega(0) = (w_perp, 0, w3) with q(0) = 1: in the
//! body frame omega_1 = w_perp cos(lambda t), omega_2 = -w_perp sin(lambda t), omega_3 = w3,
//! lambda = (I1 - I3) w3 / I1. Returns the max-norm error of the body-frame omega at T and |L(T) - L(0)| / |L|.
std::pair<Real, Real> top_error(int n_steps) {
  const Real I1 = 2.0, I3 = 1.0, w_perp = 1.5, w3 = 4.0, T = 2.0;
  RigidBody<3> b;
  b.mass = 1.0;
  b.lock_rot = {false, false, false};
  b.inertia = Vec<3>(I1, I1, I3).asDiagonal();
  b.omega = Vec<3>(w_perp, 0.0, w3);
  b.set_acceleration(Vec<3>::Zero(), 0.0);
  const Vec<3> L0 = b.angular_momentum();
  const Real dt = T / n_steps;
  for (int k = 0; k < n_steps; ++k) midpoint_step(b, dt);
  const Real lambda = (I1 - I3) * w3 / I1;
  const Vec<3> exact(w_perp * std::cos(lambda * T), -w_perp * std::sin(lambda * T), w3);
  const Vec<3> body_frame = b.q.conjugate() * b.omega;
  return {(body_frame - exact).cwiseAbs().maxCoeff(), (b.angular_momentum() - L0).norm() / L0.norm()};
}

}  // namespace

BOOST_AUTO_TEST_CASE(torque_free_symmetric_top_converges_at_order_2) {
  const auto [e1, l1] = top_error(200);
  const auto [e2, l2] = top_error(400);
  const auto [e3, l3] = top_error(800);
  const Real p_omega = std::log2(e2 / e3), p_L = std::log2(l2 / l3);
  SPH_CHECK(log().near("rigid_body top: body-frame omega order", p_omega, 2.0, 0.1,
                       "explicit midpoint (the fluid's scheme) with the exact rotation per stage: second order; errors " +
                           sph::harness::fmt(e1) + ", " + sph::harness::fmt(e2) + ", " + sph::harness::fmt(e3) +
                           " at 200/400/800 steps to T = 2 s against the exact precession"));
  SPH_CHECK(log().near("rigid_body top: angular-momentum drift order", p_L, 2.0, 0.15,
                       "L = I_w omega is conserved exactly by Euler's equations; the scheme keeps it to O(dt^2): drifts " +
                           sph::harness::fmt(l1) + ", " + sph::harness::fmt(l2) + ", " + sph::harness::fmt(l3)));
  SPH_CHECK(log().at_most("rigid_body top: body-frame omega error at 800 steps", e3, 1e-3,
                          "|omega| dt = 0.011 rad per step: the O(dt^2) error must be small in absolute terms too"));
}

BOOST_AUTO_TEST_CASE(constant_torque_about_a_principal_axis_matches_2d) {
  // 3D body, rotation about z only (x, y locked), constant torque: omega = T t / I, angle = T t^2 / (2 I) (exact
  // for the midpoint scheme: the motion is quadratic); the 2D body must give the same angle
  const Real I = 0.8, Tz = 0.3, dt = 1e-3;
  RigidBody<3> b3;
  b3.mass = 1.0;
  b3.lock_rot = {true, true, false};
  b3.inertia = Vec<3>(1.7, 1.3, I).asDiagonal();
  b3.torque = Vec<3>(0.2, -0.4, Tz);  // the x, y parts are taken by the locks
  RigidBody<2> b2;
  b2.mass = 1.0;
  b2.lock_rot = {true, true, false};
  b2.inertia = I;
  b2.torque = Tz;
  b3.set_acceleration(Vec<3>::Zero(), 0.0);
  b2.set_acceleration(Vec<2>::Zero(), 0.0);
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    midpoint_step(b3, dt);
    midpoint_step(b2, dt);
  }
  const Real t = n * dt, angle_exact = Tz * t * t / (2.0 * I);
  const Real angle3 = 2.0 * std::atan2(b3.q.z(), b3.q.w());
  SPH_CHECK(log().near_rel("rigid_body constant torque: 3D angle / exact", angle3 / angle_exact, 1.0, 1e-12,
                           "a constant angular acceleration is integrated exactly by the midpoint stages (round-off only)"));
  SPH_CHECK(log().near("rigid_body constant torque: 3D angle - 2D angle", angle3 - b2.q, 0.0, 1e-12,
                       "the 6-DOF body turning about z is the 2D body (3 DOF)"));
  SPH_CHECK(log().near("rigid_body locks: omega_x, omega_y of the locked axes", std::fabs(b3.omega[0]) + std::fabs(b3.omega[1]), 0.0, 0.0,
                       "lock = [\"rx\", \"ry\"]: the locked components keep their initial value (0) exactly"));
  SPH_CHECK(log().near_rel("rigid_body constant torque: omega_z / (T t / I)", b3.omega[2] / (Tz * t / I), 1.0, 1e-12,
                           "dω/dt = T/I about a principal axis (ω × Iω = 0)"));
}

BOOST_AUTO_TEST_CASE(dummy_kinematics_match_finite_differences) {
  // Eq. 11: u_w = U0 + omega x r, a_w = dU0/dt + alpha x r + omega x (omega x r), against central differences
  // of the rigid position x(t) = x_c(t) + R(t) r0 along a motion with constant U0-acceleration, omega and alpha
  RigidBody<3> b;
  b.mass = 1.0;
  b.lock_rot = {false, false, false};
  const Vec<3> x0(0.1, -0.2, 0.3), u0(1.0, 0.5, -2.0), a0(0.3, -0.1, 0.2), w0(0.7, -1.1, 2.3), al(0.5, 0.4, -0.6);
  const Vec<3> r0(0.05, 0.12, -0.07);
  // the motion: x_c = x0 + u0 t + a0 t^2/2; orientation: omega(t) = w0 + al t about a fixed frame, integrated finely
  auto state_at = [&](Real t) {
    RigidBody<3> s = b;
    s.x_c = x0 + u0 * t + 0.5 * a0 * t * t;
    s.u_c = u0 + a0 * t;
    s.a_c = a0;
    // q(t) = prod of exact rotations over fine sub-steps of the (linear) omega(t): midpoint rule, 4000 sub-steps
    const int m = 4000;
    for (int k = 0; k < m; ++k) {
      const Vec<3> w = w0 + al * ((k + 0.5) * t / m);
      const Real ang = w.norm() * t / m;
      if (ang != 0.0) s.q = (Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(ang, w.normalized())) * s.q).normalized();
    }
    s.omega = w0 + al * t;
    s.alpha = al;
    return s;
  };
  const Real t = 0.4, d = 1e-3;
  const RigidBody<3> sm = state_at(t - d), s0 = state_at(t), sp = state_at(t + d);
  const Vec<3> xm = sm.position(r0), xc = s0.position(r0), xp = sp.position(r0);
  const Vec<3> v_fd = (xp - xm) / (2.0 * d), a_fd = (xp - 2.0 * xc + xm) / (d * d);
  const Vec<3> r = s0.rotate(r0);
  const Real ev = (s0.velocity_at(r) - v_fd).norm() / v_fd.norm(), ea = (s0.acceleration_at(r) - a_fd).norm() / a_fd.norm();
  SPH_CHECK(log().at_most("rigid_body Eq. 11 velocity vs central difference", ev, 1e-5,
                          "central difference with step 1e-3 s: O(d^2 |omega|^2) ~ 1e-6 relative"));
  SPH_CHECK(log().at_most("rigid_body Eq. 11 acceleration vs central difference", ea, 1e-4,
                          "second central difference: O(d^2) truncation plus the fine orientation integral's O(1e-8)"));
}

BOOST_AUTO_TEST_CASE(state_round_trip) {
  RigidBody<3> b;
  b.x_c = Vec<3>(1, 2, 3);
  b.u_c = Vec<3>(-1, 0.5, 2);
  b.q = Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(0.3, Vec<3>(1, 2, 2).normalized()));
  b.omega = Vec<3>(0.1, 0.2, 0.3);
  b.alpha = Vec<3>(-0.1, 0.0, 0.4);
  b.torque = Vec<3>(5, 6, 7);
  b.force = Vec<3>(8, 9, 10);
  std::vector<Real> s;
  b.write_state(s);
  RigidBody<3> c;
  std::size_t k = 0;
  c.read_state(s, k);
  std::vector<Real> s2;
  c.write_state(s2);
  SPH_CHECK(log().holds("rigid_body 3D state round trip (checkpoint)", s == s2 && k == s.size(),
                        "a restart must continue from exactly the stored body state"));
}
