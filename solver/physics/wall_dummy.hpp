//! \file wall_dummy.hpp
//! \brief Adami et al. 2012 dummy-particle pressure, paper Eq. 9 (method.md §4), over fluid particles of all phases:
//!   p_d = [ sum_f p_f W_df + (g - a_d) . sum_f rho_f (r_d - r_f) W_df ] / sum_f W_df   (w.p; no fluid: 0, unused).
//! The pressure phase k meets, w.p_k (numerics.dummy_pressure [U], docs/method/choices.md): all_phases p_d; per_phase
//! Eq. 9 over phase k only; per_phase_max per_phase, a light phase at least the mean sum_f p_f W_df / sum_f W_df.
//! w.rho_k, w.c_k from the inverse EOS of phase k (Eq. 10), p_k clipped to its floor (cut-off, above vacuum -B).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "eos/tait.hpp"

#include "kernels/gaussian.hpp"
#include "neighbors/cell_list.hpp"
#include "particles/particles.hpp"

namespace sph::physics {

enum class DummyPressure { all_phases, per_phase, per_phase_max };

//! The rule named by numerics.dummy_pressure (case_spec.cpp checks the names at load; any other name throws).
inline DummyPressure dummy_pressure_rule(const std::string& name) {
  if (name == "all_phases") return DummyPressure::all_phases;
  if (name == "per_phase") return DummyPressure::per_phase;
  if (name == "per_phase_max") return DummyPressure::per_phase_max;
  throw InputError("numerics.dummy_pressure = \"" + name + "\" (allowed: \"per_phase\", \"per_phase_max\", \"all_phases\")");
}

//! Lowest pressure a dummy may take for phase `eos` (its cut-off, and above vacuum -B).
inline Real dummy_pressure_floor(const eos::Tait& eos) { return std::max(eos.p_min(), -0.999 * eos.B()); }

template <int D>
void wall_dummy_pressure(Walls<D>& w, const Fluid<D>& f, const CellList<D>& fluid_cells,
                         const kernels::Gaussian<D>& W, const Vec<D>& g, const std::vector<eos::Tait>& eos,
                         DummyPressure rule) {
  const Real r2_max = W.support_radius() * W.support_radius();
  const std::size_t n_phases = eos.size();
  w.p_k.resize(static_cast<std::size_t>(w.size()) * n_phases);
  w.rho_k.resize(w.p_k.size());
  w.c_k.resize(w.p_k.size());
#pragma omp parallel for schedule(static)
  for (Index d = 0; d < w.size(); ++d) {
    const Vec<D> x_d = w.x[d];
    Real sum_W[kMaxPhases] = {}, sum_pW[kMaxPhases] = {}, sum_rho_r_g[kMaxPhases] = {};  // per phase
    const Vec<D> g_rel = g - w.a[d];
    fluid_cells.visit(x_d, [&](Index b) {
      const Vec<D> r_df = x_d - f.x[b];
      const Real r2 = r_df.squaredNorm();
      if (r2 >= r2_max) return;
      const Real W_df = W.W(std::sqrt(r2));
      const int k = f.phase[b];
      sum_W[k] += W_df;
      sum_pW[k] += f.p[b] * W_df;
      sum_rho_r_g[k] += f.rho[b] * W_df * g_rel.dot(r_df);
    });
    Real all_W = 0.0, all_num = 0.0, all_pW = 0.0;
    for (std::size_t k = 0; k < n_phases; ++k) {
      all_W += sum_W[k];
      all_num += sum_pW[k] + sum_rho_r_g[k];
      all_pW += sum_pW[k];
    }
    w.kernel_sum[d] = all_W;
    w.p[d] = all_W > 0.0 ? all_num / all_W : 0.0;
    for (std::size_t k = 0; k < n_phases; ++k) {
      const std::size_t i = static_cast<std::size_t>(d) * n_phases + k;
      Real p_k = w.p[d];
      if (rule != DummyPressure::all_phases) {
        p_k = sum_W[k] > 0.0 ? (sum_pW[k] + sum_rho_r_g[k]) / sum_W[k] : w.p[d];
        if (rule == DummyPressure::per_phase_max && k > 0) p_k = std::max(p_k, all_W > 0.0 ? all_pW / all_W : 0.0);
      }
      const Real p_d = std::max(p_k, dummy_pressure_floor(eos[k]));
      const Real rho_d = eos[k].density(p_d);
      w.p_k[i] = p_d;
      w.rho_k[i] = rho_d;
      w.c_k[i] = eos[k].sound_speed(rho_d);
    }
  }
}

}  // namespace sph::physics
