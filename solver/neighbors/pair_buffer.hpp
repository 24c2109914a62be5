//! \file pair_buffer.hpp
//! \brief The neighbours of one particle, compacted: a sweep first collects the candidates of the cells (cell_list.hpp)
//! that lie within the kernel support (the branchy part), then runs its arithmetic (kernel exponential, sqrt, divisions)
//! over these contiguous arrays in loops the compiler vectorises. One buffer per thread, reused for every particle of a
//! sweep (it grows, never shrinks: no allocation once warm); neighbours keep the cell list's visit order, so every sum
//! over them is independent of the thread count.
#pragma once

#include <array>
#include <limits>
#include <vector>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

#include "core/types.hpp"
#include "kernels/gaussian.hpp"
#include "neighbors/cell_list.hpp"

namespace sph {

//! Which candidates a gather keeps besides the support test: all (phase == nullptr), or those of one
//! phase with an index below `limit` (the owned particles, halo excluded).
struct GatherFilter {
  const int* phase = nullptr;
  int want = 0;
  Index limit = std::numeric_limits<Index>::max();
  bool keeps(Index j) const { return phase == nullptr || (phase[j] == want && j < limit); }
};

template <int D>
struct PairBuffer {
  int n = 0;                             //!< neighbours collected
  std::vector<Index> b;                  //!< their indices
  std::array<std::vector<Real>, D> r_ab; //!< components of r_a - r_b [m]
  std::vector<Real> r2;                  //!< |r_ab|^2 [m^2]
  std::vector<Real> r, inv_r;            //!< |r_ab| [m], 1/|r_ab| [1/m] (kernel(W, true) only)
  std::vector<Real> F;                   //!< kernel gradient factor, grad_a W_ab = F r_ab [m^-(d+2)]
  std::vector<Real> s;                   //!< per-pair scratch of the caller

  //! Collects the particles j of `cells` (positions x) with 0 < |x_a - x_j|^2 < r2_max that `only` keeps.
  //! In 2D through the candidate block of x_a's cell (kept while the next particles stay in that cell:
  //! the positions must not change while the buffer lives, so every sweep makes its own buffers).
  void gather(const CellList<D>& cells, const std::vector<Vec<D>>& x, const Vec<D>& x_a, Real r2_max,
              const GatherFilter& only = {}) {
    n = 0;
    if constexpr (D == 2) {
      gather_block(block(cells, x, x_a, only), x_a, r2_max);
      return;
    }
    cells.visit_ranges(x_a, [&](Index lo, Index hi) {
      const std::size_t need = static_cast<std::size_t>(n + (hi - lo)) + kSlack;
      if (need > b.size()) grow(need);
#if defined(__AVX512F__) && defined(__AVX512VL__)
      if constexpr (D == 2) {
        n = gather_range_avx512(x, x_a, r2_max, only, lo, hi, n);
        return;
      }
#endif
      n = gather_range(x, x_a, r2_max, only, lo, hi, n);
    });
  }

  //! F (and with `distances` r, 1/r) of every collected pair, vectorised.
  void kernel(const kernels::Gaussian<D>& W, bool distances) {
    const Real* q = r2.data();
    Real* f = F.data();
    const int m = n;
#pragma omp simd
    for (int k = 0; k < m; ++k) f[k] = W.grad_factor_r2(q[k]);
    if (!distances) return;
    Real* rr = r.data();
    Real* ir = inv_r.data();
#pragma omp simd
    for (int k = 0; k < m; ++k) {
      rr[k] = std::sqrt(q[k]);
      ir[k] = 1.0 / rr[k];
    }
  }

  Vec<D> rvec(int k) const {
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = r_ab[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
    return v;
  }

 private:
  //! Writes past n of up to one vector width (the vector path stores whole registers).
  static constexpr std::size_t kSlack = 8;

  int gather_range(const std::vector<Vec<D>>& x, const Vec<D>& x_a, Real r2_max, const GatherFilter& only, Index lo,
                   Index hi, int m) {
    Index* bb = b.data();
    Real* q2 = r2.data();
    Real* rk[D];
    for (int d = 0; d < D; ++d) rk[d] = r_ab[static_cast<std::size_t>(d)].data();
    for (Index j = lo; j < hi; ++j) {  // branch-free compaction: write always, advance if kept
      const Vec<D> dv = x_a - x[static_cast<std::size_t>(j)];
      Real q = 0.0;
      for (int d = 0; d < D; ++d) q += dv[d] * dv[d];
      bb[m] = j;
      for (int d = 0; d < D; ++d) rk[d][m] = dv[d];
      q2[m] = q;
      m += static_cast<int>((q < r2_max) & (q != 0.0) & only.keeps(j));
    }
    return m;
  }
#if defined(__AVX512F__) && defined(__AVX512VL__)
  //! The same in 2D, eight candidates at a time: de-interleave (x, y), test, compress in registers (a
  //! compress straight to memory is microcoded on AMD Zen 4/5), store whole registers.
  int gather_range_avx512(const std::vector<Vec<D>>& x, const Vec<D>& x_a, Real r2_max, const GatherFilter& only,
                          Index lo, Index hi, int m) {
    const Real* xp = x[0].data();
    const __m512d xa = _mm512_set1_pd(x_a[0]), ya = _mm512_set1_pd(x_a[1]), r2m = _mm512_set1_pd(r2_max);
    const __m512d zero = _mm512_setzero_pd();
    const __m512i even = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), odd = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
    const __m512i limit = _mm512_set1_epi64(only.limit);
    const __m256i want = _mm256_set1_epi32(only.want);
    __m512i jv = _mm512_add_epi64(_mm512_set1_epi64(lo), _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7));
    const __m512i eight = _mm512_set1_epi64(8);
    for (Index j = lo; j < hi; j += 8) {
      const int cnt = static_cast<int>(hi - j < 8 ? hi - j : 8);
      const __mmask8 tail = static_cast<__mmask8>(cnt == 8 ? 0xFF : (1u << cnt) - 1u);
      const int nd = 2 * cnt;  // doubles to load
      const __mmask8 m0 = static_cast<__mmask8>(nd >= 8 ? 0xFF : (1u << nd) - 1u);
      const __mmask8 m1 = static_cast<__mmask8>(nd >= 16 ? 0xFF : (nd > 8 ? (1u << (nd - 8)) - 1u : 0u));
      const __m512d v0 = _mm512_maskz_loadu_pd(m0, xp + 2 * j), v1 = _mm512_maskz_loadu_pd(m1, xp + 2 * j + 8);
      const __m512d dX = _mm512_sub_pd(xa, _mm512_permutex2var_pd(v0, even, v1));
      const __m512d dY = _mm512_sub_pd(ya, _mm512_permutex2var_pd(v0, odd, v1));
      const __m512d q = _mm512_add_pd(_mm512_mul_pd(dX, dX), _mm512_mul_pd(dY, dY));
      __mmask8 k = _mm512_mask_cmp_pd_mask(tail, q, r2m, _CMP_LT_OQ) & _mm512_cmp_pd_mask(q, zero, _CMP_NEQ_OQ);
      if (only.phase != nullptr) {
        const __m256i ph = _mm256_maskz_loadu_epi32(tail, only.phase + j);
        k = static_cast<__mmask8>(k & _mm256_cmpeq_epi32_mask(ph, want) & _mm512_cmplt_epi64_mask(jv, limit));
      }
      _mm512_storeu_pd(r_ab[0].data() + m, _mm512_maskz_compress_pd(k, dX));
      _mm512_storeu_pd(r_ab[1].data() + m, _mm512_maskz_compress_pd(k, dY));
      _mm512_storeu_pd(r2.data() + m, _mm512_maskz_compress_pd(k, q));
      _mm512_storeu_si512(b.data() + m, _mm512_maskz_compress_epi64(k, jv));
      m += __builtin_popcount(static_cast<unsigned>(k));
      jv = _mm512_add_epi64(jv, eight);
    }
    return m;
  }
#endif

  //! The candidates of one cell's block (CellList::visit_block), filtered by `only` and de-interleaved
  //! once for all the particles in that cell (2D).
  struct Block {
    const CellList<D>* cells = nullptr;
    const Vec<D>* x = nullptr;
    GatherFilter only;
    long cell = -1;
    int n = 0;
    std::vector<Real> cx, cy;
    std::vector<Index> j;
  };
  std::array<Block, 2> blocks_;  // two slots: a sweep alternates between the fluid and the wall cell lists
  int next_slot_ = 0;

  static bool same(const GatherFilter& p, const GatherFilter& q) {
    return p.phase == q.phase && p.want == q.want && p.limit == q.limit;
  }

  const Block& block(const CellList<D>& cells, const std::vector<Vec<D>>& x, const Vec<D>& x_a, const GatherFilter& only) {
    const std::array<long, 3> k = cells.coords(x_a);
    const long cell = cells.index_of(k);
    Block* bl = nullptr;
    for (auto& c : blocks_)
      if (c.cells == &cells && c.x == x.data() && same(c.only, only)) bl = &c;
    if (bl != nullptr && bl->cell == cell) return *bl;
    if (bl == nullptr) {
      bl = &blocks_[static_cast<std::size_t>(next_slot_)];
      next_slot_ = 1 - next_slot_;
    }
    bl->cells = &cells;
    bl->x = x.data();
    bl->only = only;
    bl->cell = cell;
    int m = 0;
    cells.visit_block(k, [&](Index lo, Index hi) {
      const std::size_t need = static_cast<std::size_t>(m + (hi - lo)) + kSlack;
      if (need > bl->j.size()) {
        std::size_t cap = bl->j.empty() ? 256 : 2 * bl->j.size();
        while (cap < need) cap *= 2;
        bl->cx.resize(cap);
        bl->cy.resize(cap);
        bl->j.resize(cap);
      }
      Real *cx = bl->cx.data(), *cy = bl->cy.data();
      Index* jj = bl->j.data();
      for (Index j = lo; j < hi; ++j) {  // branch-free compaction: write always, advance if kept
        const Vec<D>& xj = x[static_cast<std::size_t>(j)];
        cx[m] = xj[0];
        cy[m] = xj[D >= 2 ? 1 : 0];
        jj[m] = j;
        m += static_cast<int>(only.keeps(j));
      }
    });
    bl->n = m;
    return *bl;
  }

  //! The distance test over a candidate block (2D), eight at a time with AVX-512.
  void gather_block(const Block& bl, const Vec<D>& x_a, Real r2_max) {
    const std::size_t need = static_cast<std::size_t>(bl.n) + kSlack;
    if (need > b.size()) grow(need);
    const Real *cx = bl.cx.data(), *cy = bl.cy.data();
    const Index* jj = bl.j.data();
    const int nc = bl.n;
    int m = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    Real *rx = r_ab[0].data(), *ry = r_ab[1].data(), *q2 = r2.data();  // locals: the stores cannot alias them
    Index* bb = b.data();
    const __m512d xa = _mm512_set1_pd(x_a[0]), ya = _mm512_set1_pd(x_a[1]), r2m = _mm512_set1_pd(r2_max);
    const __m512d zero = _mm512_setzero_pd();
    for (int j = 0; j < nc; j += 8) {
      const int cnt = nc - j < 8 ? nc - j : 8;
      const __mmask8 tail = static_cast<__mmask8>(cnt == 8 ? 0xFF : (1u << cnt) - 1u);
      const __m512d dX = _mm512_sub_pd(xa, _mm512_maskz_loadu_pd(tail, cx + j));
      const __m512d dY = _mm512_sub_pd(ya, _mm512_maskz_loadu_pd(tail, cy + j));
      const __m512d q = _mm512_add_pd(_mm512_mul_pd(dX, dX), _mm512_mul_pd(dY, dY));
      const __mmask8 k = _mm512_mask_cmp_pd_mask(tail, q, r2m, _CMP_LT_OQ) & _mm512_cmp_pd_mask(q, zero, _CMP_NEQ_OQ);
      _mm512_storeu_pd(rx + m, _mm512_maskz_compress_pd(k, dX));
      _mm512_storeu_pd(ry + m, _mm512_maskz_compress_pd(k, dY));
      _mm512_storeu_pd(q2 + m, _mm512_maskz_compress_pd(k, q));
      _mm512_storeu_si512(bb + m, _mm512_maskz_compress_epi64(k, _mm512_maskz_loadu_epi64(tail, jj + j)));
      m += __builtin_popcount(static_cast<unsigned>(k));
    }
#else
    Index* bb = b.data();
    Real *q2 = r2.data(), *rx = r_ab[0].data(), *ry = r_ab[D >= 2 ? 1 : 0].data();
    for (int j = 0; j < nc; ++j) {  // branch-free compaction
      const Real dx = x_a[0] - cx[j], dy = x_a[D >= 2 ? 1 : 0] - cy[j];
      Real q = 0.0;  // summed as in gather_range
      q += dx * dx;
      q += dy * dy;
      bb[m] = jj[j];
      rx[m] = dx;
      ry[m] = dy;
      q2[m] = q;
      m += static_cast<int>((q < r2_max) & (q != 0.0));
    }
#endif
    n = m;
  }

  void grow(std::size_t need) {
    std::size_t cap = b.empty() ? 256 : 2 * b.size();
    while (cap < need) cap *= 2;
    b.resize(cap);
    for (auto& v : r_ab) v.resize(cap);
    r2.resize(cap);
    r.resize(cap);
    inv_r.resize(cap);
    F.resize(cap);
    s.resize(cap);
  }
};

}  // namespace sph
