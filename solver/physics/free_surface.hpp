//! \file free_surface.hpp
//! \brief Free-surface detection of the heavy phase (method.md §7.3; Marrone et al. 2010, the div r screen of Lee et
//! al. 2008), air ignored (§7.2 step 1), walls counted as fluid: grad C_a = sum_b grad_a W_ab V_b, M_a = sum_b V_b r_ba
//! (x) grad_a W_ab, div r_a = trace M_a. div r_a >= div_r_threshold and lambda_min(M_a) > lambda_threshold: interior
//! (A_3); lambda_min <= splash_lambda: splash (A_1) [U]; else the normal n_a = -L_a grad C_a / |L_a grad C_a|, L_a = M_a^-1
//! (seed Eq. 16) and the umbrella scan decide (A_2 or A_3); interior within vicinity_radius of A_2: near_surface [U].
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/gaussian.hpp"
#include "neighbors/cell_list.hpp"
#include "neighbors/pair_buffer.hpp"
#include "particles/particles.hpp"

namespace sph::physics {

//! Classes of a heavy-phase particle (A_1, A_2, A_3 of method.md §7.2); light-phase particles: not_heavy.
//! near_surface: interior particles within vicinity_radius of a surface particle (they take its normal).
enum class SurfaceClass : std::int8_t { interior = 0, surface = 1, splash = 2, near_surface = 3, not_heavy = -1 };

struct FreeSurfaceParams {
  Real div_r_threshold = 1.5;  //!< div r below this: candidate (method.md §7.3: 1.5 in 2D, 2.4 in 3D)
  Real lambda_threshold = 0.75;//!< lambda_min(M) at or below this: candidate too (Marrone 2010's 0.75)
  Real splash_lambda = 0.2;    //!< lambda_min(M) at or below this: splash / isolated (Marrone 2010's 0.2)
  Real vicinity_radius = 0;    //!< interior particles closer than this [m] to a surface particle: near_surface (0: none)
};

//! Per-particle result, in the current particle order (valid until the next reordering).
template <int D>
struct SurfaceField {
  std::vector<SurfaceClass> cls;
  std::vector<Vec<D>> grad_C;  //!< grad C over heavy phase + walls [1/m]
  std::vector<Vec<D>> normal;  //!< outward unit normal of surface particles, and for near_surface ones
                               //!< that of the nearest surface particle (zero otherwise)
  std::vector<Real> div_r;     //!< div r [-] (lambda_min(M) is not kept, to save memory per particle)
};

namespace detail {
//! The umbrella scan (method.md §7.3): whether neighbour b, at r_ba = r_b - r_a, covers a (outward normal n,
//! T = r_a + h n): |r_ba| >= sqrt(2) h and |r_b - T| < h, or |r_ba| < sqrt(2) h and (2D) |n.(r_b - T)| + |tau.(r_b - T)|
//! < h, (3D) the angle between r_ba and n below pi/4.
template <int D>
bool hides(const Vec<D>& r_ba, const Vec<D>& n, Real h) {
  const Real d = r_ba.norm();
  const Vec<D> bT = r_ba - h * n;  // r_b - T
  if (d >= std::sqrt(2.0) * h) return bT.squaredNorm() < h * h;
  if constexpr (D == 2) {
    const Vec<D> tau(-n[1], n[0]);
    return std::fabs(n.dot(bT)) + std::fabs(tau.dot(bT)) < h;
  } else {
    return n.dot(r_ba) > d * std::sqrt(0.5);  // cone of half-angle pi/4 about n
  }
}
}  // namespace detail

//! Running sums of one heavy-phase particle over its neighbours: grad C = sum V F r_ab and
//! M = -sum V F r_ab r_ab^T (symmetric: 3 + 6 accumulators).
struct SurfaceSums {
  Real G0 = 0, G1 = 0, G2 = 0, M00 = 0, M01 = 0, M02 = 0, M11 = 0, M12 = 0, M22 = 0;
};

//! Adds the pairs of `buf` (kernel factors F filled) with volumes `volume(k)` (0 drops a pair) to S.
//! `volume` should capture by value: a by-reference capture makes the vectorised loop gather the captured
//! pointers lane by lane.
template <int D, class Volume>
void add_surface_sums(const PairBuffer<D>& buf, Volume&& volume, SurfaceSums& S) {
  const int n = buf.n;
  const Real* F = buf.F.data();
  const Real* rx = buf.r_ab[0].data();
  const Real* ry = D >= 2 ? buf.r_ab[D >= 2 ? 1 : 0].data() : rx;
  const Real* rz = D >= 3 ? buf.r_ab[D >= 3 ? 2 : 0].data() : rx;
  if constexpr (D == 2) {  // 5 accumulators: the reduction of unused ones costs as much as the loop for ~40 pairs
    Real g0 = 0, g1 = 0, m00 = 0, m01 = 0, m11 = 0;
#pragma omp simd reduction(+ : g0, g1, m00, m01, m11)
    for (int k = 0; k < n; ++k) {
      const Real VF = volume(k) * F[k];
      g0 += VF * rx[k];
      g1 += VF * ry[k];
      m00 -= VF * rx[k] * rx[k];
      m01 -= VF * rx[k] * ry[k];
      m11 -= VF * ry[k] * ry[k];
    }
    S.G0 += g0, S.G1 += g1, S.M00 += m00, S.M01 += m01, S.M11 += m11;
  } else {  // reduction variables of the function's own scope, added to the particle's sums after the loop
    Real g0 = 0, g1 = 0, g2 = 0, m00 = 0, m01 = 0, m02 = 0, m11 = 0, m12 = 0, m22 = 0;
#pragma omp simd reduction(+ : g0, g1, g2, m00, m01, m02, m11, m12, m22)
    for (int k = 0; k < n; ++k) {
      const Real VF = volume(k) * F[k];
      g0 += VF * rx[k];
      m00 -= VF * rx[k] * rx[k];
      if constexpr (D >= 2) {
        g1 += VF * ry[k];
        m01 -= VF * rx[k] * ry[k];
        m11 -= VF * ry[k] * ry[k];
      }
      if constexpr (D >= 3) {
        g2 += VF * rz[k];
        m02 -= VF * rx[k] * rz[k];
        m12 -= VF * ry[k] * rz[k];
        m22 -= VF * rz[k] * rz[k];
      }
    }
    S.G0 += g0, S.G1 += g1, S.G2 += g2, S.M00 += m00, S.M01 += m01, S.M02 += m02, S.M11 += m11, S.M12 += m12, S.M22 += m22;
  }
}

//! Marks particle i as not heavy (light phase): no class, no normal, no grad C.
template <int D>
void clear_surface(std::size_t i, SurfaceField<D>& out) {
  out.cls[i] = SurfaceClass::not_heavy;
  out.grad_C[i].setZero();
  out.normal[i].setZero();
  out.div_r[i] = 0.0;
}

//! Classifies heavy-phase particle i from its complete sums S (heavy neighbours and walls): the screens,
//! the normal and the umbrella scan over the entries k of `nb` (its fluid neighbours) with heavy(k).
template <int D, class Heavy>
void classify_particle(std::size_t i, const SurfaceSums& S, const PairBuffer<D>& nb, Heavy&& heavy, const FreeSurfaceParams& prm,
                       Real h, SurfaceField<D>& out) {
  Vec<D> gC;
  Mat<D> Ms;
  const Real gs[3] = {S.G0, S.G1, S.G2}, ms[3][3] = {{S.M00, S.M01, S.M02}, {S.M01, S.M11, S.M12}, {S.M02, S.M12, S.M22}};
  for (int d = 0; d < D; ++d) {
    gC[d] = gs[d];
    for (int e = 0; e < D; ++e) Ms(d, e) = ms[d][e];
  }
  out.grad_C[i] = gC;
  out.normal[i].setZero();
  const Real div_r = Ms.trace();
  out.div_r[i] = div_r;
  Real lambda_min;
  if constexpr (D == 2) {  // the smaller root of the characteristic polynomial of a symmetric 2x2 matrix
    const Real mean = 0.5 * (S.M00 + S.M11), half_diff = 0.5 * (S.M00 - S.M11);
    lambda_min = mean - std::sqrt(half_diff * half_diff + S.M01 * S.M01);
  } else {
    Eigen::SelfAdjointEigenSolver<Mat<D>> eig;
    eig.computeDirect(Ms, Eigen::EigenvaluesOnly);
    lambda_min = eig.eigenvalues()[0];
  }
  if (div_r >= prm.div_r_threshold && lambda_min > prm.lambda_threshold) {
    out.cls[i] = SurfaceClass::interior;
    return;
  }
  if (lambda_min <= prm.splash_lambda) {
    out.cls[i] = SurfaceClass::splash;
    return;
  }
  const Vec<D> Lg = Ms.ldlt().solve(gC);
  const Real nrm = Lg.norm();
  if (!(nrm > 0.0)) {  // a symmetric neighbourhood: no preferred direction, nothing to scan against
    out.cls[i] = SurfaceClass::interior;
    return;
  }
  const Vec<D> n = -Lg / nrm;
  bool hidden = false;  // the umbrella scan over the heavy-phase neighbours (walls excluded: a wall rising above the water beside a
  // surface particle does not cover it)
  for (int k = 0; k < nb.n && !hidden; ++k)
    if (heavy(k)) hidden = detail::hides<D>(-nb.rvec(k), n, h);
  out.cls[i] = hidden ? SurfaceClass::interior : SurfaceClass::surface;
  if (!hidden) out.normal[i] = n;
}

//! Sizes `out` for the N owned particles of `f` (every entry is then set by the sweep).
template <int D>
void resize_surface(const Fluid<D>& f, SurfaceField<D>& out) {
  const std::size_t N = static_cast<std::size_t>(f.n_local);
  out.cls.resize(N);
  out.grad_C.resize(N);
  out.normal.resize(N);
  out.div_r.resize(N);
}

//! The vicinity of the surface, after every particle is classified (positions those of the classification):
//! interior particles whose support the surface cuts see grad C pointing into the fluid, and an unprojected
//! shift would push them out through the surface (it inflates the water: shifting_disorder). Those closer
//! than vicinity_radius to a surface particle become near_surface with the normal of the nearest one [U].
template <int D>
void mark_near_surface(const Fluid<D>& f, const CellList<D>& fluid_cells, const FreeSurfaceParams& prm, SurfaceField<D>& out,
                       std::vector<Real>& scratch) {
  if (prm.vicinity_radius <= 0.0) return;
  const Index N = f.n_local;
  const Real r2_v = prm.vicinity_radius * prm.vicinity_radius;
  // Per interior particle the squared distance to the nearest surface particle found so far (below r2_v:
  // near_surface); its normal is copied as it improves (a surface particle's normal is final here, an
  // interior particle's unused), so no index array is kept. The classes change only after the scan.
  std::vector<Real>& best = scratch;
  best.assign(static_cast<std::size_t>(N), r2_v);
  for (Index s = 0; s < N; ++s) {  // serial over the (few) surface particles, scattering to their neighbours
    if (out.cls[static_cast<std::size_t>(s)] != SurfaceClass::surface) continue;
    fluid_cells.visit(f.x[s], [&](Index b) {
      const std::size_t j = static_cast<std::size_t>(b);
      if (b >= N || out.cls[j] != SurfaceClass::interior) return;
      const Real r2 = (f.x[b] - f.x[s]).squaredNorm();
      if (r2 < best[j]) best[j] = r2, out.normal[j] = out.normal[static_cast<std::size_t>(s)];
    });
  }
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < N; ++a)
    if (best[static_cast<std::size_t>(a)] < r2_v) out.cls[static_cast<std::size_t>(a)] = SurfaceClass::near_surface;
}

//! Classifies the heavy-phase (phase 0) particles of `f` (sorted by `fluid_cells`) in a sweep of its own.
//! The time step does not call it: its first rate sweep does the same sums (riemann_sph.hpp); the output and
//! the studies do.
template <int D>
void detect_free_surface(const Fluid<D>& f, const Walls<D>& w, const CellList<D>& fluid_cells, const CellList<D>& wall_cells,
                         const kernels::Gaussian<D>& W, const FreeSurfaceParams& prm, SurfaceField<D>& out,
                         std::vector<Real>& scratch) {
  static_assert(D >= 2, "free-surface detection needs 2 or 3 dimensions");
  const Index N = f.n_local;
  resize_surface(f, out);
  const Real h = W.h(), r2_max = W.support_radius2(), V_w = w.volume;
  // V = m/rho once per particle (bit-identical to forming it per pair); `scratch` (the caller's, e.g. a
  // buffer of the rate sweep, to save memory per particle) holds it, then the near-surface distances
  std::vector<Real>& V = scratch;
  V.resize(f.x.size());
  {
    const Real *m_f = f.m.data(), *rho_f = f.rho.data();
    Real* v = V.data();
    const Index n_all = static_cast<Index>(f.x.size());
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < n_all; ++b) v[b] = m_f[b] / rho_f[b];
  }
  const Real* V_f = V.data();
#pragma omp parallel
  {
    PairBuffer<D> nb, wb;  // heavy-phase fluid neighbours, wall neighbours
#pragma omp for schedule(static)
    for (Index a = 0; a < N; ++a) {
      const std::size_t i = static_cast<std::size_t>(a);
      if (f.phase[a] != 0) {
        clear_surface(i, out);
        continue;
      }
      const Vec<D> x_a = f.x[a];
      SurfaceSums S;
      nb.gather(fluid_cells, f.x, x_a, r2_max, GatherFilter{f.phase.data(), 0});
      nb.kernel(W, false);
      const Index* bf = nb.b.data();
      add_surface_sums(nb, [V_f, bf](int k) { return V_f[static_cast<std::size_t>(bf[k])]; }, S);
      if (w.size() > 0) {
        wb.gather(wall_cells, w.x, x_a, r2_max);
        wb.kernel(W, false);
        add_surface_sums(wb, [V_w](int) { return V_w; }, S);
      }
      classify_particle(i, S, nb, [](int) { return true; }, prm, h, out);
    }
  }
  mark_near_surface(f, fluid_cells, prm, out, scratch);
}

}  // namespace sph::physics
