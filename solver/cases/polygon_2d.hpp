//! \file polygon_2d.hpp
//! \brief Closed 2D polygons for geometry builders: inside test (crossing number), distance to the
//! boundary, area centroid, rigid rotation about a point. Vertices in order (either orientation).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/types.hpp"

namespace sph::cases {

struct Polygon2 {
  std::vector<Vec<2>> v;

  //! Crossing-number test (points on the boundary may go either way).
  bool inside(const Vec<2>& p) const {
    bool in = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const Vec<2>& a = v[i];
      const Vec<2>& b = v[j];
      if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
    }
    return in;
  }
  //! Distance from p to the nearest edge [m].
  Real distance(const Vec<2>& p) const {
    Real d2 = std::numeric_limits<Real>::infinity();
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const Vec<2> e = v[i] - v[j];
      const Real L2 = e.squaredNorm();
      const Real s = L2 > 0 ? std::clamp((p - v[j]).dot(e) / L2, Real(0), Real(1)) : Real(0);
      d2 = std::min(d2, (p - (v[j] + s * e)).squaredNorm());
    }
    return std::sqrt(d2);
  }
  //! Signed area (> 0 counter-clockwise) [m^2].
  Real area() const {
    Real a = 0;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) a += v[j][0] * v[i][1] - v[i][0] * v[j][1];
    return 0.5 * a;
  }
  //! Area centroid [m].
  Vec<2> centroid() const {
    Vec<2> c = Vec<2>::Zero();
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const Real cr = v[j][0] * v[i][1] - v[i][0] * v[j][1];
      c += cr * (v[j] + v[i]);
    }
    return c / (6.0 * area());
  }
  Real min_y() const {
    Real y = std::numeric_limits<Real>::infinity();
    for (const auto& p : v) y = std::min(y, p[1]);
    return y;
  }
};

//! p rotated by angle theta [rad] (counter-clockwise) about centre c.
inline Vec<2> rotate_about(const Vec<2>& p, const Vec<2>& c, Real theta) {
  const Real cs = std::cos(theta), sn = std::sin(theta);
  const Vec<2> r = p - c;
  return c + Vec<2>(cs * r[0] - sn * r[1], sn * r[0] + cs * r[1]);
}

}  // namespace sph::cases
