//! \file test_signal_measures.cpp
//! \brief Unit tests of the signal measures the validation checks are built on (solver/app/validate_data.cpp):
//! peak, impulse, the pulse's 10-90 % rise and width at half maximum, the box average, the noise RMS and the
//! RMS difference, against a sampled triangle pulse whose measures are known in closed form; and the rule for
//! samples without data (a dry probe before or after the signal counts as zero gauge, a gap inside it leaves a
//! crossing there undetermined); and the bridging of short gaps for a two-phase record.
#define BOOST_TEST_MODULE signal_measures
#include <cmath>
#include <limits>

#include "app/validate_data.hpp"
#include "unit/test_support.hpp"

using sph::test::log;
namespace v = sph::app::validate;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A triangle pulse: zero until t_a, a linear rise to P at t_p, a linear fall to zero at t_b, zero after;
// sampled every dt from 0 to 2 ms, every break point on a sample, so every linear interpolation is exact.
constexpr double P = 1e5, t_a = 0.5e-3, t_p = 1.0e-3, t_b = 1.5e-3, dt = 1e-6;
double triangle(double t) {
  if (t <= t_a || t >= t_b) return 0.0;
  return t <= t_p ? P * (t - t_a) / (t_p - t_a) : P * (t_b - t) / (t_b - t_p);
}
v::Curve sampled(double (*f)(double)) {
  v::Curve c;
  for (int k = 0; k <= 2000; ++k) c.x.push_back(k * dt), c.y.push_back(f(k * dt));
  return c;
}
const v::Window kAll{-1.0, 1.0};
}  // namespace

BOOST_AUTO_TEST_CASE(triangle_pulse) {
  const v::Pulse p = v::pulse(sampled(triangle), kAll);
  SPH_CHECK(log().near_rel("triangle: peak [Pa]", p.peak, P, 1e-12, "the apex is a sample: 1e5 Pa"));
  SPH_CHECK(log().near("triangle: time of peak [s]", p.x_peak, t_p, 1e-12, "the apex at 1 ms"));
  SPH_CHECK(log().near_rel("triangle: impulse [Pa s]", p.impulse, 0.5 * P * (t_b - t_a), 1e-9,
                           "area of the triangle P (t_b - t_a)/2 = 50 Pa s; the trapezoid rule is exact on a piecewise-linear signal"));
  SPH_CHECK(log().near_rel("triangle: 10-90 % rise [s]", p.rise, 0.8 * (t_p - t_a), 1e-9,
                           "a linear rise over 0.5 ms crosses 10 % and 90 % of the peak 0.4 ms apart"));
  SPH_CHECK(log().near_rel("triangle: width at half maximum [s]", p.fwhm, 0.5 * (t_b - t_a), 1e-9,
                           "a triangle's width at half height is half its base: 0.5 ms"));
  // a window whose ends are not samples: the impulse interpolates the signal to them
  const double lo = 0.7505e-3, hi = 1.2495e-3;
  const double tail = 0.5 * (lo - t_a) * triangle(lo);  // each cut-off tail, by symmetry the same on both sides
  SPH_CHECK(log().near_rel("triangle: impulse on [0.7505, 1.2495] ms [Pa s]", v::impulse(sampled(triangle), {lo, hi}),
                           0.5 * P * (t_b - t_a) - 2 * tail, 1e-9,
                           "the triangle's area less its two cut-off tails (t - t_a) p(t)/2: the window's ends are interpolated"));
}

BOOST_AUTO_TEST_CASE(no_data) {
  // a dry probe before the pulse arrives and after it has passed: no data counts as zero gauge pressure
  v::Curve dry = sampled(triangle);
  for (std::size_t k = 0; k < dry.x.size(); ++k)
    if (dry.x[k] < t_a - 0.5 * dt || dry.x[k] > t_b + 0.5 * dt) dry.y[k] = kNaN;
  const v::Pulse d = v::pulse(dry, kAll);
  SPH_CHECK(log().near_rel("dry before and after: impulse [Pa s]", d.impulse, 0.5 * P * (t_b - t_a), 1e-9,
                           "no data outside the pulse is zero gauge: the triangle's 50 Pa s"));
  SPH_CHECK(log().near_rel("dry before and after: 10-90 % rise [s]", d.rise, 0.8 * (t_p - t_a), 1e-9,
                           "the crossings lie on samples with data: 0.4 ms as without the dry stretches"));
  SPH_CHECK(log().near_rel("dry before and after: width at half maximum [s]", d.fwhm, 0.5 * (t_b - t_a), 1e-9,
                           "0.5 ms as without the dry stretches"));
  // a gap inside the rise (0.60-0.65 ms, between 20 % and 30 % of the peak): no particle within reach in a
  // two-phase run is not the atmosphere, so the 10 % crossing behind it is undetermined; the 50 % one is not
  v::Curve gap = sampled(triangle);
  for (std::size_t k = 0; k < gap.x.size(); ++k)
    if (gap.x[k] > 0.6e-3 && gap.x[k] < 0.65e-3) gap.y[k] = kNaN;
  const v::Pulse g = v::pulse(gap, kAll);
  SPH_CHECK(log().holds("gap in the rise: 10-90 % rise undetermined (nan)", std::isnan(g.rise),
                        "the 10 % crossing lies behind a stretch without data between samples with data; counting the gap "
                        "as zero would give a rise from the gap's edge (0.30 ms instead of 0.40)"));
  SPH_CHECK(log().near_rel("gap in the rise: width at half maximum [s]", g.fwhm, 0.5 * (t_b - t_a), 1e-9,
                           "both half-maximum crossings lie between the gap and the end: still 0.5 ms"));
  SPH_CHECK(log().near_rel("gap in the rise: peak [Pa]", g.peak, P, 1e-12, "samples without data are skipped by the peak"));
}

BOOST_AUTO_TEST_CASE(bridged_gaps) {
  // a two-phase record's gap (no fluid within reach) bridged linearly when at most max_gap long: exact on the
  // triangle's linear flanks, so the impulse is the triangle's again; a longer gap and the dry ends stay nan
  v::Curve c = sampled(triangle);
  for (std::size_t k = 0; k < c.x.size(); ++k)
    if ((c.x[k] > 0.6e-3 && c.x[k] < 0.65e-3) || c.x[k] < t_a - 0.5 * dt) c.y[k] = kNaN;
  const v::Curve b = v::bridge_gaps(c, 0.1e-3);
  SPH_CHECK(log().near_rel("bridged gap: impulse [Pa s]", v::impulse(b, kAll), 0.5 * P * (t_b - t_a), 1e-9,
                           "the gap 0.60-0.65 ms lies on the linear rise: bridged, the triangle's 50 Pa s exactly"));
  SPH_CHECK(log().holds("bridged gap: the dry start stays without data", std::isnan(b.y[0]),
                        "no data before the first sample with data is a dry probe, not a gap: not bridged"));
  SPH_CHECK(log().near("gap time [s]", v::gap_time(c, 0.0), 0.05e-3, 1e-12,
                       "from the last sample with data before the gap (0.60 ms) to the first after it (0.65 ms): 0.05 ms; the dry start is no gap"));
  SPH_CHECK(log().near("gap time from x0 inside the gap [s]", v::gap_time(c, 0.62e-3), 0.03e-3, 1e-12,
                       "counted from x0 = 0.62 ms to 0.65 ms: 0.03 ms"));
  const v::Curve n = v::bridge_gaps(c, 0.04e-3);
  SPH_CHECK(log().near_rel("gap longer than max_gap: impulse [Pa s]", v::impulse(n, kAll), v::impulse(c, kAll), 1e-12,
                           "a 0.05 ms gap with max_gap 0.04 ms is not bridged: the same impulse as the record with the gap read as zero"));
  SPH_CHECK(log().holds("gap longer than max_gap: impulse below the triangle's", v::impulse(n, kAll) < 0.5 * P * (t_b - t_a) - 1.0,
                        "the unbridged gap reads as zero gauge on the rise (20-30 % of the peak over 0.05 ms, about 1.25 Pa s less)"));
}

BOOST_AUTO_TEST_CASE(averages_and_differences) {
  // the box average reproduces a linear signal wherever the box fits inside the record
  v::Curve lin;
  for (int k = 0; k <= 1000; ++k) lin.x.push_back(k * dt), lin.y.push_back(3.0 + 2e3 * k * dt);
  const double w = 20 * dt;
  const v::Curve avg = v::box_average(lin, w);
  double worst = 0;
  for (std::size_t k = 0; k < lin.x.size(); ++k)
    if (lin.x[k] > w && lin.x[k] < lin.x.back() - w) worst = std::max(worst, std::fabs(avg.y[k] - lin.y[k]));
  SPH_CHECK(log().at_most("box average of a linear signal: largest error", worst, 1e-12,
                          "the mean of a linear function over a centred box is its middle value: round-off only"));
  // noise: a constant plus a sampled +-A alternation (the fastest signal a record holds)
  constexpr double A = 50.0;
  v::Curve zz;
  for (int k = 0; k <= 1000; ++k) zz.x.push_back(k * dt), zz.y.push_back(1e3 + (k % 2 ? A : -A));
  SPH_CHECK(log().near_rel("noise RMS of a +-A alternation [Pa]", v::noise_rms(zz, 0.0, w), A, 1e-9,
                           "all of it is faster than 1/width: the trapezoid of every sample interval cancels the alternation, so "
                           "the box average is the constant and the RMS is A"));
  // the RMS difference of a curve against itself shifted by a constant
  v::Curve ref;
  for (int k = 0; k <= 100; ++k) ref.x.push_back(5e-6 + 10 * k * dt), ref.y.push_back(triangle(5e-6 + 10 * k * dt) + 3.0);
  int used = 0;
  const double d = v::rms_diff(sampled(triangle), ref, kAll, used);
  SPH_CHECK(log().near_rel("RMS difference against the signal + 3 Pa [Pa]", d, 3.0, 1e-9,
                           "sim interpolated at the reference abscissae (between samples: exact, piecewise linear) differs by 3 Pa everywhere"));
  SPH_CHECK(log().near("RMS difference: reference points used", used, 101, 0.5, "all 101 reference points lie inside the sampled range"));
}
