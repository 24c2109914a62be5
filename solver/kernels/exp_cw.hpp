//! \file exp_cw.hpp
//! \brief exp(x) for |x| <= 700 in plain arithmetic, so that a pair loop calling it vectorises (glibc's exp is a scalar
//! call: docs/dev/benchmark.md). Cody-Waite reduction x = n ln2 + r, |r| <= ln2/2, ln2 split in a 32-bit head and a
//! tail; exp(r) by its Taylor polynomial of degree 13 (below 2e-17 relative on |r| <= 0.347); 2^n from the exponent
//! bits. test_kernel: at most 2 ulp from std::exp on [-9, 0] and |x| <= 700. No range, NaN or infinity checks: the
//! kernel calls it with x = -q^2, q < 3 only.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/types.hpp"

namespace sph::kernels {

inline Real exp_cw(Real x) {
  constexpr Real kLog2e = 1.4426950408889634;
  constexpr Real kLn2Hi = 6.93147180369123816490e-01;  // ln 2 to 32 bits: n * kLn2Hi exact for |n| < 2^21
  constexpr Real kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  const Real n = std::nearbyint(x * kLog2e);
  const Real r = (x - n * kLn2Hi) - n * kLn2Lo;
  Real p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::int64_t bits = (static_cast<std::int64_t>(n) + 1023) << 52;  // 2^n
  Real two_n;
  std::memcpy(&two_n, &bits, sizeof two_n);
  return p * two_n;
}

}  // namespace sph::kernels
