//! \file make_body.cpp
//! \brief make_body<D>: the RigidBody<D> of [[body]] k (method.md §5): mass, inertia (0: left to the
//! builder, which knows the body's shape), motion, initial velocity (3D: and angular velocity), locks.
#include <Eigen/Cholesky>
#include <string>

#include "cases/builders.hpp"
#include "core/error.hpp"

namespace sph::cases {

template <int D>
RigidBody<D> make_body(const run::CaseSpec& spec, int k, const Vec<D>& x_c) {
  const run::BodySpec& bs = spec.bodies.at(static_cast<std::size_t>(k));
  RigidBody<D> b;
  b.name = bs.name;
  b.mass = bs.mass;
  b.prescribed = bs.motion == "prescribed";
  for (int d = 0; d < D; ++d) {
    b.v0[d] = bs.velocity[static_cast<std::size_t>(d)];
    b.a0[d] = bs.acceleration[static_cast<std::size_t>(d)];
  }
  b.u_c = b.v0;
  b.x_c = x_c;
  b.lock_rot = {false, false, false};
  if constexpr (D == 3) {
    b.inertia << bs.inertia_3d[0], bs.inertia_products[0], bs.inertia_products[1],  //
        bs.inertia_products[0], bs.inertia_3d[1], bs.inertia_products[2],         //
        bs.inertia_products[1], bs.inertia_products[2], bs.inertia_3d[2];
    if (!b.inertia.isZero(0.0) && b.inertia.llt().info() != Eigen::Success)
      throw InputError("body[" + std::to_string(k) + "].inertia and inertia_products of \"" + bs.name +
                       "\" do not form a positive definite tensor (allowed: all zero for the builder's uniform body, or a "
                       "physical inertia: positive moments, each below the sum of the other two, small enough products)");
    if (!b.prescribed)
      for (int d = 0; d < 3; ++d) b.omega[d] = bs.angular_velocity[static_cast<std::size_t>(d)];
  } else {
    b.inertia = bs.inertia;
  }
  for (const auto& l : bs.lock) {
    for (int d = 0; d < D; ++d)
      if (l == std::string(1, "xyz"[d])) b.lock[static_cast<std::size_t>(d)] = true;
    if (l == "rotation") b.lock_rot = {true, true, true};
    for (int d = 0; d < 3; ++d)
      if (l == std::string("r") + "xyz"[d]) b.lock_rot[static_cast<std::size_t>(d)] = true;
  }
  return b;
}

template RigidBody<2> make_body<2>(const run::CaseSpec&, int, const Vec<2>&);
template RigidBody<3> make_body<3>(const run::CaseSpec&, int, const Vec<3>&);

}  // namespace sph::cases
