//! \file particles.hpp
//! \brief Structure-of-arrays particle storage: fluid particles of any number of phases, and wall
//! dummy particles (Adami et al. 2012) with their prescribed motion. One array per field; particles
//! are reordered by cell when the cell list is rebuilt. Halo (ghost) particles, when a domain
//! decomposition adds them, occupy the range [n_local, size()) of the fluid arrays and are read, never
//! updated, by the sweeps.
#pragma once

#include <cstring>
#include <type_traits>
#include <vector>

#include "core/types.hpp"

namespace sph {

//! Most fluid phases a case may declare (fixed-size per-phase sums in the dummy-pressure sweep).
inline constexpr std::size_t kMaxPhases = 4;

template <int D>
struct Fluid {
  std::vector<Vec<D>> x;    //!< position [m]
  std::vector<Vec<D>> u;    //!< velocity [m/s]
  std::vector<Real> rho;    //!< density [kg/m^3]
  std::vector<Real> p;      //!< pressure (gauge) [Pa], from the phase EOS
  std::vector<Real> c;      //!< sound speed [m/s], from the phase EOS
  std::vector<Real> m;      //!< mass [kg] (per unit depth^(3-D))
  std::vector<int> phase;   //!< phase index (0 = heavy phase, water)
  std::vector<Index> id;    //!< permanent particle id
  Index n_local = 0;        //!< particles owned (updated) by this process; the rest is halo

  Index size() const { return static_cast<Index>(x.size()); }
  void add(const Vec<D>& xa, const Vec<D>& ua, Real rho_a, Real m_a, int phase_a) {
    x.push_back(xa);
    u.push_back(ua);
    rho.push_back(rho_a);
    p.push_back(0.0);
    c.push_back(0.0);
    m.push_back(m_a);
    phase.push_back(phase_a);
    id.push_back(static_cast<Index>(id.size()));
    n_local = size();
  }
};

//! Prescribed rigid translation of a wall group: x(t) = x(0) + v0 t + a0 t^2/2 (fixed walls: zero).
template <int D>
struct WallMotion {
  Vec<D> v0 = Vec<D>::Zero();  //!< initial velocity [m/s]
  Vec<D> a0 = Vec<D>::Zero();  //!< constant acceleration [m/s^2]
  Vec<D> displacement(Real t) const { return v0 * t + 0.5 * a0 * t * t; }
  Vec<D> velocity(Real t) const { return v0 + a0 * t; }
  Vec<D> acceleration(Real) const { return a0; }
  bool fixed() const { return v0.isZero() && a0.isZero(); }
};

template <int D>
struct Walls {
  std::vector<Vec<D>> x0;    //!< position at t = 0 [m]
  std::vector<Vec<D>> x;     //!< current position [m]
  std::vector<Vec<D>> u;     //!< wall velocity u_w [m/s] (used in the Riemann pair, method.md §4)
  std::vector<Vec<D>> a;     //!< wall acceleration a_d [m/s^2] (enters Eq. 9)
  std::vector<Real> p;       //!< dummy pressure p_d (Eq. 9) [Pa]
  std::vector<Real> kernel_sum;  //!< sum_f W_df (0: the dummy sees no fluid)
  std::vector<Real> p_k;     //!< pressure a phase-k particle meets at the dummy (numerics.dummy_pressure), same layout [Pa]
  std::vector<Real> rho_k;   //!< dummy density per phase k, Eq. 10 with phase k's EOS: [d * n_phases + k] [kg/m^3]
  std::vector<Real> c_k;     //!< dummy sound speed per phase k [m/s], same layout
  std::vector<int> group;    //!< index into motions
  std::vector<int> body;     //!< rigid body index, -1 for walls with a prescribed (or no) motion
  std::vector<Vec<D>> r0;    //!< body dummies: offset from the body centre at t = 0 [m]
  std::vector<Index> id;
  std::vector<WallMotion<D>> motions;  //!< one per group; group 0 is the fixed walls
  Real volume = 0;           //!< dummy volume dx^D [m^D]

  Index size() const { return static_cast<Index>(x.size()); }
  void add(const Vec<D>& xa, int group_a, int body_a = -1, const Vec<D>& r0_a = Vec<D>::Zero()) {
    body.push_back(body_a);
    r0.push_back(r0_a);
    x0.push_back(xa);
    x.push_back(xa);
    u.push_back(Vec<D>::Zero());
    a.push_back(Vec<D>::Zero());
    p.push_back(0.0);
    kernel_sum.push_back(0.0);
    group.push_back(group_a);
    id.push_back(static_cast<Index>(id.size()));
  }
  //! Moves every dummy of a prescribed-motion group to its state at time t (body dummies: see bodies).
  void set_time(Real t) {
    for (Index i = 0; i < size(); ++i) {
      if (body[i] >= 0) continue;
      const WallMotion<D>& mo = motions[static_cast<std::size_t>(group[i])];
      x[i] = x0[i] + mo.displacement(t);
      u[i] = mo.velocity(t);
      a[i] = mo.acceleration(t);
    }
  }
};

//! Applies the permutation `order` (new index k holds old particle order[k]) to a field.
template <class T>
void permute(std::vector<T>& v, const std::vector<Index>& order, std::vector<T>& scratch) {
  scratch.resize(v.size());
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) scratch[static_cast<std::size_t>(k)] = v[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
  v.swap(scratch);
}

//! The same through a scratch of another trivially copyable type at least as wide, copied back instead
//! of swapped: a buffer that is dead at that point serves any field (to save memory per particle).
template <class T, class S>
void permute_through(std::vector<T>& v, const std::vector<Index>& order, std::vector<S>& scratch) {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_copyable_v<S> && sizeof(T) <= sizeof(S),
                "permute_through needs trivially copyable fields and a scratch element at least as wide");
  scratch.resize(v.size());
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k)
    std::memcpy(&scratch[static_cast<std::size_t>(k)], &v[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])], sizeof(T));
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) std::memcpy(&v[static_cast<std::size_t>(k)], &scratch[static_cast<std::size_t>(k)], sizeof(T));
}

}  // namespace sph
