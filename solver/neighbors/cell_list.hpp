//! \file cell_list.hpp
//! \brief Cell-linked list on a uniform grid covering the case domain, for neighbour searches within a radius R (3h plus
//! a skin, so that the list built at the start of a step stays valid while particles move during it): cells of side
//! R / kSubcells (why 2: docs/dev/benchmark.md) in counting-sort order (axis 0 fastest), visited per row of cells along
//! axis 0 within the ball's chord. The visit order is fixed, so every gather sum is independent of the thread count;
//! positions outside the grid are clamped into the edge cells, whose slabs reach to infinity (test_neighbors).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace sph {

template <int D>
class CellList {
 public:
  //! Cells per search radius along each axis.
  static constexpr int kSubcells = 2;
  static constexpr Real kHuge = 1e300;

  //! Grid over [lo, hi] for searches within `radius` [m].
  CellList(const Vec<D>& lo, const Vec<D>& hi, Real radius)
      : lo_(lo), radius_(radius), cell_(radius / kSubcells), inv_cell_(1.0 / cell_) {
    ncell_total_ = 1;
    for (int d = 0; d < D; ++d) {
      n_[d] = static_cast<long>(std::floor((hi[d] - lo[d]) * inv_cell_)) + 1;
      ncell_total_ *= n_[d];
    }
    if (ncell_total_ > 400000000L) throw InputError("the domain has too many neighbour cells (> 4e8): enlarge dx or shrink [domain]");
    start_.assign(static_cast<std::size_t>(ncell_total_) + 1, 0);
  }

  //! Cell index of a position (clamped to the grid; positions outside are caught by the domain check).
  long cell_of(const Vec<D>& x) const {
    long idx = 0;
    for (int d = D - 1; d >= 0; --d) idx = idx * n_[d] + coord(x[d], d);
    return idx;
  }

  //! The cell of a position as integer coordinates (clamped to the grid), and its index.
  std::array<long, 3> coords(const Vec<D>& x) const {
    std::array<long, 3> k{0, 0, 0};
    for (int d = 0; d < D; ++d) k[static_cast<std::size_t>(d)] = coord(x[d], d);
    return k;
  }
  long index_of(const std::array<long, 3>& k) const { return (k[2] * n_[1] + k[1]) * n_[0] + k[0]; }

  //! Counting sort of the positions by cell; returns `order` (sorted k holds old order[k]).
  //! After the caller permutes its arrays with `order`, cell c holds particles [start(c), start(c+1)).
  //! No per-particle key or per-cell fill array is kept (to save memory per particle): the cell of a
  //! particle is computed twice, and the scatter advances start_[c + 1] (counts shifted by one cell), which
  //! ends as the start of cell c + 1.
  const std::vector<Index>& build(const std::vector<Vec<D>>& x) {
    const std::size_t N = x.size();
    std::fill(start_.begin(), start_.end(), 0);
    for (std::size_t i = 0; i < N; ++i) ++start_[static_cast<std::size_t>(cell_of(x[i])) + 1];
    // exclusive prefix sum shifted by one: start_[c + 1] = first slot of cell c
    Index run = 0;
    for (std::size_t c = 1; c < start_.size(); ++c) {
      const Index count = start_[c];
      start_[c] = run;
      run += count;
    }
    order_.resize(N);
    for (std::size_t i = 0; i < N; ++i) order_[static_cast<std::size_t>(start_[static_cast<std::size_t>(cell_of(x[i])) + 1]++)] = static_cast<Index>(i);
    return order_;  // now start_[c] = first slot of cell c, start_[c + 1] = one past its last
  }

  //! Calls f(b) for every particle b of this list (positions of the last build) whose cell meets the
  //! ball of radius R about x: a superset of the particles within R of x.
  template <class F>
  void visit(const Vec<D>& x, F&& f) const {
    visit_ranges(x, [&](Index lo, Index hi) {
      for (Index b = lo; b < hi; ++b) f(b);
    });
  }

  //! Ranges f(lo, hi) covering the visit of EVERY position in cell k: per row of cells along axis 0 within
  //! kSubcells rows of k (the ball of radius R = kSubcells cells about any point of cell k reaches no
  //! further), the cells within kSubcells columns of k, clamped to the grid; rows in the order of
  //! visit_ranges, so a gather that tests the distance keeps the same particles in the same order as
  //! through visit_ranges (test_neighbors). In 2D, 5 x 5 cells: 95 candidates for 40 neighbours (2.4
  //! per neighbour against 2.0) but shared by the 3.8 particles of a cell.
  template <class F>
  void visit_block(const std::array<long, 3>& k, F&& f) const {
    std::array<long, 3> k_lo{0, 0, 0}, k_hi{0, 0, 0};
    for (int d = 0; d < D; ++d) {
      const std::size_t i = static_cast<std::size_t>(d);
      k_lo[i] = std::max(k[i] - kSubcells, 0L);
      k_hi[i] = std::min(k[i] + kSubcells, n_[d] - 1);
    }
    for (long k2 = k_lo[2]; k2 <= k_hi[2]; ++k2)
      for (long k1 = k_lo[1]; k1 <= k_hi[1]; ++k1) {
        const long row = (k2 * n_[1] + k1) * n_[0];
        f(start_[static_cast<std::size_t>(row + k_lo[0])], start_[static_cast<std::size_t>(row + k_hi[0]) + 1]);
      }
  }

  //! The same particles as contiguous index ranges f(lo, hi), one per row of cells along axis 0.
  template <class F>
  void visit_ranges(const Vec<D>& x, F&& f) const {
    const Real R2 = radius_ * radius_ * (1.0 + 1e-12);  // the chord rounded outwards
    std::array<long, 3> k_lo{0, 0, 0}, k_hi{0, 0, 0};
    for (int d = 1; d < D; ++d) {
      k_lo[static_cast<std::size_t>(d)] = coord(x[d] - radius_, d);
      k_hi[static_cast<std::size_t>(d)] = coord(x[d] + radius_, d);
    }
    auto gap = [&](long k, int d) {  // distance from x[d] to the slab of cells k along axis d; the edge slabs
      // reach to infinity (they hold the positions clamped into them)
      const Real a = k == 0 ? -kHuge : lo_[d] + static_cast<Real>(k) * cell_;
      const Real b = k == n_[d] - 1 ? kHuge : lo_[d] + static_cast<Real>(k + 1) * cell_;
      return x[d] < a ? a - x[d] : (x[d] > b ? x[d] - b : 0.0);
    };
    for (long k2 = k_lo[2]; k2 <= k_hi[2]; ++k2) {
      const Real g2 = D >= 3 ? gap(k2, 2) : 0.0;
      for (long k1 = k_lo[1]; k1 <= k_hi[1]; ++k1) {
        const Real g1 = D >= 2 ? gap(k1, 1) : 0.0;
        const Real w2 = R2 - g1 * g1 - g2 * g2;
        if (w2 < 0.0) continue;
        const Real w = std::sqrt(w2);
        const long row = (k2 * n_[1] + k1) * n_[0];
        f(start_[static_cast<std::size_t>(row + coord(x[0] - w, 0))], start_[static_cast<std::size_t>(row + coord(x[0] + w, 0)) + 1]);
      }
    }
  }

 private:
  long coord(Real xd, int d) const {
    const long k = static_cast<long>(std::floor((xd - lo_[d]) * inv_cell_));
    return k < 0 ? 0 : (k >= n_[d] ? n_[d] - 1 : k);
  }

  Vec<D> lo_;
  Real radius_;
  Real cell_;
  Real inv_cell_;
  std::array<long, 3> n_{1, 1, 1};
  long ncell_total_ = 1;
  std::vector<Index> start_, order_;
};

}  // namespace sph
