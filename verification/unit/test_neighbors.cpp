//! \file test_neighbors.cpp
//! \brief Unit tests of the pieces the pair loops are built from: the vectorisable exponential exp_cw
//! (solver/kernels/exp_cw.hpp) against std::exp, and the neighbour gather (cell_list.hpp + pair_buffer.hpp)
//! against a brute-force search, on a jittered 2D and 3D cloud with empty and crowded cells, with and
//! without the phase filter, from points inside and outside the grid.
#define BOOST_TEST_MODULE neighbors
#include "unit/test_support.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "kernels/exp_cw.hpp"
#include "neighbors/pair_buffer.hpp"

namespace {

using sph::Index;
using sph::Real;
using sph::Vec;
using sph::test::log;

//! Distance in units in the last place between a and b (both finite, same sign).
Real ulps(Real a, Real b) { return std::fabs(a - b) / (std::nextafter(std::fabs(b), 1e300) - std::fabs(b)); }

//! Brute-force neighbours of x_a: indices j with 0 < |x_a - x_j|^2 < r2 (and phase[j] == 0 when filtered).
template <int D>
std::vector<Index> brute(const std::vector<Vec<D>>& x, const Vec<D>& x_a, Real r2, const std::vector<int>* phase) {
  std::vector<Index> out;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const Real q = (x_a - x[j]).squaredNorm();
    if (q > 0.0 && q < r2 && (phase == nullptr || (*phase)[j] == 0)) out.push_back(static_cast<Index>(j));
  }
  return out;
}

template <int D>
void check_gather(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> U(0.0, 1.0);
  const Real dx = 0.01, h = 1.2 * dx, R = 3.25 * h;
  const int n = D == 2 ? 40 : 14;
  std::vector<Vec<D>> x;
  std::vector<int> phase;
  // a jittered lattice with a hole (empty cells) and a clump (crowded cells)
  const int total = D == 2 ? n * n : n * n * n;
  for (int i = 0; i < total; ++i) {
    Vec<D> p;
    int rem = i;
    for (int d = 0; d < D; ++d) {
      p[d] = (rem % n + 0.5 + 0.4 * (U(rng) - 0.5)) * dx;
      rem /= n;
    }
    if ((p - Vec<D>::Constant(0.1)).norm() < 0.05) continue;  // hole
    x.push_back(p);
    phase.push_back(U(rng) < 0.3 ? 1 : 0);
  }
  for (int i = 0; i < 200; ++i) {  // clump near one corner
    x.push_back(Vec<D>::Constant(0.3) + 0.3 * dx * Vec<D>::NullaryExpr([&] { return U(rng); }));
    phase.push_back(0);
  }
  const Vec<D> lo = Vec<D>::Constant(-R), hi = Vec<D>::Constant(n * dx + R);
  sph::CellList<D> cells(lo, hi, R);
  const auto& order = cells.build(x);
  std::vector<Vec<D>> xs(x.size());
  std::vector<int> ps(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) xs[k] = x[static_cast<std::size_t>(order[k])], ps[k] = phase[static_cast<std::size_t>(order[k])];
  sph::PairBuffer<D> nb;
  const Real r2 = 9.0 * h * h;
  long mismatches = 0, pairs = 0, unsorted = 0, reordered = 0;
  std::vector<Vec<D>> centres(xs.begin(), xs.end());
  for (int i = 0; i < 50; ++i) centres.push_back(Vec<D>::NullaryExpr([&] { return (n + 2) * dx * U(rng) - dx; }));  // also off-lattice, outside
  for (int filtered = 0; filtered < 2; ++filtered) {
    for (const Vec<D>& c : centres) {
      nb.gather(cells, xs, c, r2, filtered ? sph::GatherFilter{ps.data(), 0} : sph::GatherFilter{});
      std::vector<Index> got(nb.b.begin(), nb.b.begin() + nb.n);
      std::vector<Index> want = brute<D>(xs, c, r2, filtered ? &ps : nullptr);
      // the sorted order: each row of cells ascending (rows in a fixed order), so the set must match
      std::vector<Index> got_sorted = got;
      std::sort(got_sorted.begin(), got_sorted.end());
      mismatches += got_sorted != want;
      // and in the order of the per-point visit (CellList::visit): in 2D the gather runs over the candidate
      // block of the point's cell, which must keep the neighbours in that order (the sums, and so every
      // result, are then those of the visit)
      std::vector<Index> visit_order;
      cells.visit(c, [&](Index j) {
        const Real q = (c - xs[static_cast<std::size_t>(j)]).squaredNorm();
        if (q < r2 && q != 0.0 && (!filtered || ps[static_cast<std::size_t>(j)] == 0)) visit_order.push_back(j);
      });
      reordered += got != visit_order;
      pairs += nb.n;
      for (int k = 0; k < nb.n; ++k) {  // the stored geometry belongs to the stored index
        const Vec<D> r = c - xs[static_cast<std::size_t>(nb.b[static_cast<std::size_t>(k)])];
        unsorted += std::fabs(nb.r2[static_cast<std::size_t>(k)] - r.squaredNorm()) > 1e-15 * r2 || (nb.rvec(k) - r).norm() > 1e-15;
      }
    }
  }
  const std::string d = std::to_string(D);
  SPH_CHECK(log().at_most("gather_" + d + "D_sets_differ_from_brute_force", static_cast<double>(mismatches), 0,
                          "every point (particles, random points inside and outside the grid; all and phase-0 only) must "
                          "see exactly the particles a brute-force search finds within 3h"));
  SPH_CHECK(log().at_most("gather_" + d + "D_order_differs_from_visit", static_cast<double>(reordered), 0,
                          "the gathered neighbours come in the visit order of CellList::visit (rows, then index), "
                          "whatever candidate set the gather scans"));
  SPH_CHECK(log().at_most("gather_" + d + "D_pairs_with_wrong_geometry", static_cast<double>(unsorted), 0,
                          "r_ab and r^2 stored with each neighbour are those of that neighbour"));
  SPH_CHECK(log().at_least("gather_" + d + "D_pairs_seen", static_cast<double>(pairs), 1000,
                           "the test exercises the search (a vacuous comparison would pass with no pairs)"));
}

}  // namespace

BOOST_AUTO_TEST_CASE(exp_cw_matches_std_exp) {
  // the kernel's range x = -q^2, q < 3, densely; and the whole documented range |x| <= 700 sparsely
  Real worst_kernel = 0.0, worst_wide = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const Real x = -9.0 * i / 200000.0;
    worst_kernel = std::max(worst_kernel, ulps(sph::kernels::exp_cw(x), std::exp(x)));
  }
  for (int i = 0; i <= 20000; ++i) {
    const Real x = -700.0 + 1400.0 * i / 20000.0;
    worst_wide = std::max(worst_wide, ulps(sph::kernels::exp_cw(x), std::exp(x)));
  }
  SPH_CHECK(log().at_most("exp_cw_ulps_on_kernel_range", worst_kernel, 2.0,
                          "Cody-Waite reduction + degree-13 Taylor: truncation < 2e-17, so rounding alone (<= 2 ulp) is "
                          "left; the kernel, and hence every pair sum, stays within round-off of the std::exp kernel"));
  SPH_CHECK(log().at_most("exp_cw_ulps_on_700", worst_wide, 2.0, "the same bound on the documented range |x| <= 700"));
  SPH_CHECK(log().near("exp_cw_of_zero", sph::kernels::exp_cw(0.0), 1.0, 0.0, "exp(0) = 1 exactly (n = 0, r = 0)"));
}

BOOST_AUTO_TEST_CASE(gather_matches_brute_force_2d) { check_gather<2>(11); }
BOOST_AUTO_TEST_CASE(gather_matches_brute_force_3d) { check_gather<3>(12); }
