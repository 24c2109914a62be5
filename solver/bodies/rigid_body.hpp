//! \file rigid_body.hpp
//! \brief Rigid bodies (paper Eq. 11-12, method.md §5): wall dummies moving rigidly with the centre, r_w = R r_w0,
//! u_w = U0 + omega x r_w, a_w = dU0/dt + domega/dt x r_w + omega x (omega x r_w). Free motion: dU0/dt = F/M + g;
//! 2D (3 DOF) domega/dt = T/I about z; 3D (6 DOF) Euler's equations in the world frame, domega/dt = I_w^-1 (T - omega x
//! I_w omega), I_w = R I_body R^T, R from a unit quaternion. Per-axis locks (world axes) keep the initial velocity
//! component; or a prescribed U0(t) = v0 + a0 t. 1D bodies translate only. advance(): the fluid's explicit midpoint.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "core/types.hpp"

namespace sph {

//! Angular quantities (angle rate, torque): a scalar about z in 1D/2D, a vector in 3D.
template <int D>
using Angular = std::conditional_t<D == 3, Vec<3>, Real>;

template <int D>
inline Angular<D> angular_zero() {
  if constexpr (D == 3) return Vec<3>::Zero();
  else return 0.0;
}

//! The moment r x F (2D: its z component; 1D: 0).
template <int D>
inline Angular<D> moment(const Vec<D>& r, const Vec<D>& F) {
  if constexpr (D == 3) return r.cross(F);
  else if constexpr (D == 2) return r[0] * F[1] - r[1] * F[0];
  else return 0.0;
}

template <int D>
struct RigidBody {
  using Orientation = std::conditional_t<D == 3, Eigen::Quaternion<Real>, Real>;  //!< 2D: angle theta [rad]
  using Inertia = std::conditional_t<D == 3, Mat<3>, Real>;                       //!< about the centre, body axes

  std::string name;
  Real mass = 0;            //!< [kg] (2D: kg per metre of depth)
  Inertia inertia{};        //!< 2D: I_zz [kg m]; 3D: the tensor in the body axes (the world axes at t = 0) [kg m^2]
  bool prescribed = false;  //!< prescribed motion: U0(t) = v0 + a0 t (fluid force measured only)
  Vec<D> v0 = Vec<D>::Zero(), a0 = Vec<D>::Zero();
  std::array<bool, D> lock{};           //!< locked translation axes (velocity stays at its initial value)
  std::array<bool, 3> lock_rot{true, true, true};  //!< locked rotation about world x, y, z (2D: only z is used)

  // state
  Vec<D> x_c = Vec<D>::Zero();   //!< centre [m]
  Vec<D> u_c = Vec<D>::Zero();   //!< centre velocity U0 [m/s]
  Vec<D> a_c = Vec<D>::Zero();   //!< centre acceleration dU0/dt [m/s^2] (last evaluation)
  Orientation q = identity();    //!< orientation (2D: theta [rad]; 3D: unit quaternion, body -> world)
  Angular<D> omega = angular_zero<D>();   //!< angular velocity [1/s] (3D: world frame)
  Angular<D> alpha = angular_zero<D>();   //!< angular acceleration [1/s^2] (last evaluation)
  Vec<D> force = Vec<D>::Zero(); //!< fluid force F_fw on the body [N; N/m in 2D] (last evaluation)
  Angular<D> torque = angular_zero<D>();  //!< fluid torque about x_c [N m; N in 2D] (last evaluation)

  static Orientation identity() {
    if constexpr (D == 3) return Eigen::Quaternion<Real>::Identity();
    else return 0.0;
  }
  //! Whether any rotation is free (a prescribed body never rotates).
  bool rotates() const {
    if (prescribed || D == 1) return false;
    return D == 2 ? !lock_rot[2] : !(lock_rot[0] && lock_rot[1] && lock_rot[2]);
  }

  //! Rigid position of a dummy with reference offset r0 (offset from the centre at t = 0).
  Vec<D> position(const Vec<D>& r0) const { return x_c + rotate(r0); }
  //! r_w = R r0: the current offset.
  Vec<D> rotate(const Vec<D>& r0) const {
    if constexpr (D == 2) {
      const Real c = std::cos(q), s = std::sin(q);
      return Vec<D>(c * r0[0] - s * r0[1], s * r0[0] + c * r0[1]);
    } else if constexpr (D == 3) {
      return q * r0;
    } else {
      return r0;
    }
  }
  //! Eq. 11: u_w = U0 + omega x r_w (2D: omega (-r_y, r_x)).
  Vec<D> velocity_at(const Vec<D>& r) const {
    if constexpr (D == 2) return u_c + omega * Vec<D>(-r[1], r[0]);
    else if constexpr (D == 3) return u_c + omega.cross(r);
    else return u_c;
  }
  //! Eq. 11: a_w = dU0/dt + domega/dt x r_w + omega x (omega x r_w) (2D: the last term is -omega^2 r).
  Vec<D> acceleration_at(const Vec<D>& r) const {
    if constexpr (D == 2) return a_c + alpha * Vec<D>(-r[1], r[0]) - omega * omega * r;
    else if constexpr (D == 3) return a_c + alpha.cross(r) + omega.cross(omega.cross(r));
    else return a_c;
  }
  //! 3D: the inertia tensor in the world frame, I_w = R I_body R^T [kg m^2].
  Inertia world_inertia() const {
    if constexpr (D == 3) {
      const Mat<3> R = q.toRotationMatrix();
      return R * inertia * R.transpose();
    } else {
      return inertia;
    }
  }
  //! Angular momentum about the centre (2D: I omega; 3D: I_w omega).
  Angular<D> angular_momentum() const {
    if constexpr (D == 3) return world_inertia() * omega;
    else return inertia * omega;
  }
  //! Rotational kinetic energy 1/2 omega . I_w omega [J; J/m in 2D].
  Real rotational_energy() const {
    if constexpr (D == 3) return 0.5 * omega.dot(world_inertia() * omega);
    else return 0.5 * inertia * omega * omega;
  }

  //! Eq. 12 (or the prescribed motion): sets a_c and alpha from force, torque and gravity g.
  void set_acceleration(const Vec<D>& g, Real t) {
    (void)t;
    if (prescribed) {
      a_c = a0;
      alpha = angular_zero<D>();
      return;
    }
    a_c = force / mass + g;
    for (int d = 0; d < D; ++d)
      if (lock[static_cast<std::size_t>(d)]) a_c[d] = 0.0;
    if constexpr (D == 2) {
      alpha = (!lock_rot[2] && inertia > 0) ? torque / inertia : 0.0;
    } else if constexpr (D == 3) {
      alpha.setZero();
      if (!rotates()) return;
      const Mat<3> I_w = world_inertia();
      alpha = I_w.ldlt().solve(torque - omega.cross(I_w * omega));  // Euler's equations, world frame
      for (int d = 0; d < 3; ++d)
        if (lock_rot[static_cast<std::size_t>(d)]) alpha[d] = 0.0;
    }
  }

  //! One stage of the explicit midpoint (the fluid's scheme): the state of `from` advanced by tau with the
  //! rates (u_c, a_c, omega, alpha) of `rate`. 3D: q = exp(tau omega / 2) q_from (exact rotation by
  //! |omega| tau about omega, renormalised).
  void advance(const RigidBody& from, const RigidBody& rate, Real tau) {
    x_c = from.x_c + tau * rate.u_c;
    if constexpr (D == 3) {
      const Real angle = tau * rate.omega.norm();
      if (angle > 0.0) {
        q = (Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(angle, rate.omega.normalized())) * from.q).normalized();
      } else {
        q = from.q;
      }
    } else {
      q = from.q + tau * rate.omega;
    }
    u_c = from.u_c + tau * rate.a_c;
    omega = from.omega + tau * rate.alpha;
  }

  //! The time-dependent state as numbers (checkpoints): x_c, u_c, a_c, force, then q, omega, alpha, torque.
  void write_state(std::vector<Real>& out) const {
    for (const Vec<D>* v : {&x_c, &u_c, &a_c, &force})
      for (int d = 0; d < D; ++d) out.push_back((*v)[d]);
    if constexpr (D == 3) {
      for (Real s : {q.w(), q.x(), q.y(), q.z()}) out.push_back(s);
      for (const Vec<3>* v : {&omega, &alpha, &torque})
        for (int d = 0; d < 3; ++d) out.push_back((*v)[d]);
    } else {
      for (Real s : {q, omega, alpha, torque}) out.push_back(s);
    }
  }
  //! Reads what write_state wrote, from in[k] on; advances k.
  void read_state(const std::vector<Real>& in, std::size_t& k) {
    for (Vec<D>* v : {&x_c, &u_c, &a_c, &force})
      for (int d = 0; d < D; ++d) (*v)[d] = in.at(k++);
    if constexpr (D == 3) {
      const Real w = in.at(k), x = in.at(k + 1), y = in.at(k + 2), z = in.at(k + 3);
      q = Eigen::Quaternion<Real>(w, x, y, z);
      k += 4;
      for (Vec<3>* v : {&omega, &alpha, &torque})
        for (int d = 0; d < 3; ++d) (*v)[d] = in.at(k++);
    } else {
      for (Real* s : {&q, &omega, &alpha, &torque}) *s = in.at(k++);
    }
  }
};

}  // namespace sph
