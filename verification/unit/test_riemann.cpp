//! \file test_riemann.cpp
//! \brief Unit tests of the pairwise Riemann solvers (paper Eq. 4-5; method.md §1.2-1.3): PVRS limits,
//! p*_ab = p*_ba (momentum antisymmetry), Galilean invariance; the limiter is zero in expansion, equals
//! Monaghan's artificial-viscosity form in compression, respects its cap; typical phi values.
#define BOOST_TEST_MODULE riemann
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "eos/tait.hpp"
#include "riemann/registry.hpp"
#include "unit/test_support.hpp"

using namespace sph::riemann;
using sph::test::log;

namespace {
const sph::eos::Tait kWater(1000.0, 5.5 / 0.015, 7.0, true);
const sph::eos::Tait kAir(1.0, 340.0, 1.4, true);

FaceState state(const sph::eos::Tait& eos, double rho, double u) {
  return {rho, u, eos.pressure(rho), eos.sound_speed(rho)};
}
double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }
}  // namespace

BOOST_AUTO_TEST_CASE(pvrs_limits) {
  const PairGeometry g{1.2e-3, 1e-3};
  const FaceState s = state(kWater, 1003.0, 0.7);
  const StarState eq = Pvrs{}(s, s, g);
  SPH_CHECK(log().at_most("equal states: u*", rel(eq.u_star, s.u), 1e-15, "method.md §1.2: equal states give (u, p)"));
  SPH_CHECK(log().at_most("equal states: p*", rel(eq.p_star, s.p), 1e-15, "method.md §1.2"));

  // Z_L = Z_R = Z: p* = (p_L+p_R)/2 + Z (u_L-u_R)/2, u* = (u_L+u_R)/2 + (p_L-p_R)/(2Z)
  const FaceState L{1000.0, 1.0, 2.0e5, 370.0}, R{1000.0, -0.5, 1.0e5, 370.0};
  const double Z = 1000.0 * 370.0;
  const StarState sym = Pvrs{}(L, R, g);
  SPH_CHECK(log().at_most("equal impedance: p*", rel(sym.p_star, 0.5 * (L.p + R.p) + 0.5 * Z * (L.u - R.u)), 1e-14,
                          "method.md §1.2 limit Z_L = Z_R"));
  SPH_CHECK(log().at_most("equal impedance: u*", rel(sym.u_star, 0.5 * (L.u + R.u) + (L.p - R.p) / (2 * Z)), 1e-14,
                          "method.md §1.2 limit Z_L = Z_R"));

  // Z_L -> infinity: u* -> u_L, p* -> p_R + Z_R (u_L - u_R); the soft medium controls the interface
  const FaceState hard{1e12, 2.0, 3.0e3, 1e6}, soft = state(kAir, 1.0, 0.5);
  const StarState lim = Pvrs{}(hard, soft, g);
  SPH_CHECK(log().at_most("Z_L -> inf: u* -> u_L", rel(lim.u_star, hard.u), 1e-12, "method.md §1.2 stiff-left limit"));
  SPH_CHECK(log().at_most("Z_L -> inf: p* -> p_R + Z_R(u_L-u_R)",
                          rel(lim.p_star, soft.p + soft.rho * soft.c * (hard.u - soft.u)), 1e-12,
                          "method.md §1.2 stiff-left limit (Z_L/Z_R = 2.9e15)"));
}

// Swapping a <-> b swaps L <-> R and flips e_ab, so the normal velocities change sign.
template <class Solver>
void check_antisymmetry_and_galilean(const Solver& solver, const std::string& name) {
  const PairGeometry g{1.2e-3, 0.9e-3};
  double worst_p = 0.0, worst_u = 0.0, worst_gal_p = 0.0, worst_gal_u = 0.0;
  const FaceState pairs[][2] = {
      {state(kWater, 1004.0, 3.0), state(kWater, 1000.5, -2.0)},
      {state(kWater, 1001.0, 5.5), state(kAir, 1.02, 0.0)},
      {state(kAir, 1.1, -1.0), state(kWater, 1000.2, 4.0)},
      {state(kWater, 1000.2, -1.0), state(kWater, 1003.0, 2.0)},
  };
  for (const auto& pr : pairs) {
    const FaceState& L = pr[0];
    const FaceState& R = pr[1];
    const StarState ab = solver(L, R, g);
    const StarState ba = solver({R.rho, -R.u, R.p, R.c}, {L.rho, -L.u, L.p, L.c}, g);
    worst_p = std::max(worst_p, rel(ba.p_star, ab.p_star));
    worst_u = std::max(worst_u, std::fabs(ba.u_star + ab.u_star) / (std::fabs(ab.u_star) + 1e-300));
    const double U = 17.3;  // Galilean shift [m/s]
    const StarState sh = solver({L.rho, L.u + U, L.p, L.c}, {R.rho, R.u + U, R.p, R.c}, g);
    worst_gal_p = std::max(worst_gal_p, rel(sh.p_star, ab.p_star));
    worst_gal_u = std::max(worst_gal_u, std::fabs(sh.u_star - U - ab.u_star) / (std::fabs(U) + std::fabs(ab.u_star)));
  }
  SPH_CHECK(log().at_most(name + ": p*_ab = p*_ba", worst_p, 1e-14,
                          "method.md §1.1: swap symmetry makes the pair force antisymmetric (momentum conserved)"));
  SPH_CHECK(log().at_most(name + ": u*_ab = -u*_ba", worst_u, 1e-13, "method.md §1.1: swap flips e_ab"));
  SPH_CHECK(log().at_most(name + ": Galilean p*", worst_gal_p, 1e-13,
                          "method.md §1.2: a uniform velocity shift leaves p* unchanged"));
  SPH_CHECK(log().at_most(name + ": Galilean u*", worst_gal_u, 1e-14,
                          "method.md §1.2: a uniform velocity shift shifts u* by the same amount"));
}

BOOST_AUTO_TEST_CASE(antisymmetry_and_galilean_invariance) {
  check_antisymmetry_and_galilean(Pvrs{}, "pvrs");
  check_antisymmetry_and_galilean(PvrsLimited{0.03}, "pvrs_limited");
  check_antisymmetry_and_galilean(Central{}, "central");
}

BOOST_AUTO_TEST_CASE(limiter_zero_in_expansion) {
  const PairGeometry g{1.2e-3, 1e-3};
  const FaceState L = state(kWater, 1002.0, -1.0), R = state(kAir, 1.01, 2.0);  // u_L < u_R: separating
  const double zL = L.rho * L.c, zR = R.rho * R.c;
  const StarState s = PvrsLimited{0.03}(L, R, g);
  const double p_no_diss = (zR * L.p + zL * R.p) / (zL + zR);
  SPH_CHECK(log().at_most("expansion: phi = 0", std::fabs(limiter_phi(L, R, zL, zR, g, 0.03)), 0.0,
                          "method.md §1.3: max[rho~(u_L-u_R), 0] = 0 when the pair separates"));
  SPH_CHECK(log().at_most("expansion: p* has no dissipation", rel(s.p_star, p_no_diss), 1e-15, "method.md §1.3"));
  const StarState eq = PvrsLimited{0.03}(L, {R.rho, L.u, R.p, R.c}, g);  // u_L = u_R: 0/0 must not appear
  SPH_CHECK(log().holds("u_L = u_R gives a finite p*", std::isfinite(eq.p_star), "lambda is never formed (0/0)"));
}

BOOST_AUTO_TEST_CASE(limiter_equals_artificial_viscosity_in_compression) {
  // p*_diss = phi D (u_L-u_R)/2 = alpha (h/r) cbar rho~ (u_L-u_R)/2 (method.md §1.3 derivation)
  const double alpha = 0.03, h = 1.2e-3;
  double worst = 0.0;
  for (double r : {1e-3, 1.5e-3, 2.5e-3, 3.5e-3}) {
    const PairGeometry g{h, r};
    const FaceState pairs[][2] = {{state(kWater, 1001.0, 2.0), state(kWater, 1000.0, -1.0)},
                                  {state(kWater, 1000.0, 5.5), state(kAir, 1.0, 0.0)},
                                  {state(kAir, 1.02, 30.0), state(kAir, 1.0, -10.0)}};
    for (const auto& pr : pairs) {
      const FaceState &L = pr[0], &R = pr[1];
      const double zL = L.rho * L.c, zR = R.rho * R.c;
      const double p_diss = PvrsLimited{alpha}(L, R, g).p_star - Pvrs{}(L, R, g).p_star +
                            zL * zR * (L.u - R.u) / (zL + zR);  // isolate phi * Z_L Z_R du/(Z_L+Z_R)
      const double rho_tilde = 2 * L.rho * R.rho / (L.rho + R.rho);
      const double av = alpha * (h / r) * 0.5 * (L.c + R.c) * rho_tilde * (L.u - R.u) / 2.0;
      worst = std::max(worst, rel(p_diss, av));
    }
  }
  SPH_CHECK(log().at_most("compression: p*_diss = Monaghan AV", worst, 1e-12,
                          "method.md §1.3: for u_L > u_R the limiter is exactly alpha (h/r) cbar rho~ du / 2"));
}

BOOST_AUTO_TEST_CASE(limiter_cap_and_typical_values) {
  const double alpha = 0.03, dx = 2e-3, h = 1.2 * dx;
  const FaceState w1 = state(kWater, 1000.0, 1.0), w2 = state(kWater, 1000.0, 0.0);
  const double zw = w1.rho * w1.c;
  SPH_CHECK(log().near_rel("phi water-water r=dx", limiter_phi(w1, w2, zw, zw, {h, dx}, alpha), 0.036, 1e-12,
                           "method.md §1.3: phi = alpha h/r = 0.036 for equal states at r = dx"));
  SPH_CHECK(log().near_rel("phi water-water r=2dx", limiter_phi(w1, w2, zw, zw, {h, 2 * dx}, alpha), 0.018, 1e-12,
                           "method.md §1.3: 0.018 at r = 2dx"));
  // water-air pair at r = dx with the paper's fluids at rest density: phi = 0.0374, cap c_RL/D = 523
  const FaceState a = state(kAir, 1.0, 0.0);
  const double za = a.rho * a.c;
  const double phi_wa = limiter_phi(w1, a, zw, za, {h, dx}, alpha);
  SPH_CHECK(log().near("phi water-air r=dx", phi_wa, 0.0374, 5e-5, "method.md §1.3 quotes 0.0374 (3 digits)"));
  const double D = 2 * zw * za / (zw + za);
  SPH_CHECK(log().near("D water-air", D, 679.4, 0.05, "method.md §1.3 quotes D = 679.4"));
  // the cap binds when r is tiny: single phase cap = c_RL/D = 1 (pvrs_limited -> pvrs)
  const PairGeometry tiny{h, 1e-9};
  SPH_CHECK(log().near_rel("single-phase cap = 1", limiter_phi(w1, w2, zw, zw, tiny, alpha), 1.0, 1e-14,
                           "method.md §1.3: c_RL/D = 1 exactly for equal states"));
  SPH_CHECK(log().at_most("capped pvrs_limited = pvrs",
                          rel(PvrsLimited{alpha}(w1, w2, tiny).p_star, Pvrs{}(w1, w2, tiny).p_star), 1e-14,
                          "at the cap the limited dissipation is the full PVRS dissipation"));
  const double cap_wa = limiter_phi(w1, a, zw, za, tiny, alpha);
  SPH_CHECK(log().near("water-air cap c_RL/D", cap_wa, 523.0, 0.5, "method.md §1.3 quotes 523 (3 digits)"));
}

BOOST_AUTO_TEST_CASE(fast_form_equals_literal_eq5) {
  // PvrsLimited evaluates Eq. 5 in a form with fewer divisions; it must equal the literal Eq. 5 with phi.
  double worst = 0.0;
  for (double r : {1e-9, 5e-4, 1e-3, 2.5e-3, 3.5e-3}) {
    const PairGeometry g{1.2e-3, r};
    const FaceState pairs[][2] = {{state(kWater, 1001.0, 2.0), state(kWater, 1000.0, -1.0)},
                                  {state(kWater, 1000.0, 5.5), state(kAir, 1.0, 0.0)},
                                  {state(kAir, 1.02, 30.0), state(kWater, 1000.3, -10.0)},
                                  {state(kAir, 1.02, -3.0), state(kAir, 1.0, 10.0)}};
    for (const auto& pr : pairs) {
      const FaceState &L = pr[0], &R = pr[1];
      const double zL = L.rho * L.c, zR = R.rho * R.c;
      const double phi = limiter_phi(L, R, zL, zR, g, 0.03);
      const double literal = (zR * L.p + zL * R.p + phi * zL * zR * (L.u - R.u)) / (zL + zR);
      worst = std::max(worst, std::fabs(PvrsLimited{0.03}(L, R, g).p_star - literal) / std::fabs(literal));
    }
  }
  SPH_CHECK(log().at_most("fast form of Eq. 5 = literal Eq. 5", worst, 1e-13,
                          "algebraic identity phi Z_L Z_R/(Z_L+Z_R) = phi D/2 (pvrs_limited.hpp); only round-off remains"));
}

BOOST_AUTO_TEST_CASE(well_balanced_pair_at_rest) {
  // Two water particles at rest 1 mm apart vertically, pressures differing by exactly the hydrostatic
  // rho~ g dz (rho~ the pair's harmonic-mean density): the well-balanced u* (g_dr = g . (r_b - r_a)) is 0
  // to round-off in both pressure-based solvers, and pvrs_limited's solve() with the square roots given
  // equals its operator().
  const double g = 9.81, dz = 1e-3;
  FaceState L = state(kWater, 1000.1, 0.0), R = state(kWater, 1000.0, 0.0);
  const double rho_t = 2.0 * L.rho * R.rho / (L.rho + R.rho);
  L.p = R.p + rho_t * g * dz;  // b below a: p_b - p_a = rho~ g dz, g . (r_b - r_a) = g dz (g pointing down)
  const PairGeometry geo{1.2e-3, dz, g * dz};
  const double scale = (L.p - R.p) / (L.rho * L.c + R.rho * R.c);  // the u* of the unbalanced Eq. 4
  const double u_pvrs = Pvrs{}(L, R, geo).u_star, u_lim = PvrsLimited{0.03}(L, R, geo).u_star;
  SPH_CHECK(log().at_most("pvrs well-balanced u* at rest", std::fabs(u_pvrs) / scale, 1e-9,
                          "p_L - p_R is all hydrostatic: the balanced u* vanishes (relative to the Eq. 4 value)"));
  SPH_CHECK(log().at_most("pvrs_limited well-balanced u* at rest", std::fabs(u_lim) / scale, 1e-9,
                          "as for pvrs: the limited solver removes the same rho~ g_dr"));
  const StarState a = PvrsLimited{0.03}(L, R, geo), b = PvrsLimited{0.03}.solve(L, R, geo, std::sqrt(L.rho), std::sqrt(R.rho));
  SPH_CHECK(log().at_most("pvrs_limited solve() = operator()", std::fabs(a.p_star - b.p_star) + std::fabs(a.u_star - b.u_star), 0.0,
                          "the same arithmetic with the square roots passed in (the rate sweep keeps them per particle)"));
}

BOOST_AUTO_TEST_CASE(dissipative_u_star_term) {
  // numerics.u_star_dp_limit = "dissipative" (face_state.hpp): Eq. 4's term delta = p_L - p_R - rho~ g_dr is kept
  // where it has the sign of p_L - p_R (its energy rate -K (p_L - p_R) delta is then <= 0) and dropped otherwise.
  // A vertical pair at rest (b below a, dz = 1 mm) with p_L - p_R = 1.5 and 0.5 times the hydrostatic difference:
  // delta = +0.5 and -0.5 times it, kept and dropped; with "none" both kept; without gravity always kept.
  const double g = 9.81, dz = 1e-3, h = 1.2e-3;
  FaceState L = state(kWater, 1000.1, 0.0), R = state(kWater, 1000.0, 0.0);
  const double rho_t = 2.0 * L.rho * R.rho / (L.rho + R.rho), hydro = rho_t * g * dz, Zs = L.rho * L.c + R.rho * R.c;
  const auto u_of = [&](double ratio, double g_dr, double dis, bool limited) {
    FaceState Lr = L;
    Lr.p = R.p + ratio * hydro;
    const PairGeometry geo = PairGeometry::with_inv_r(h, dz, 1.0 / dz, g_dr, 0.0, dis);
    return limited ? PvrsLimited{0.03}(Lr, R, geo).u_star : Pvrs{}(Lr, R, geo).u_star;
  };
  for (const bool limited : {false, true}) {
    const std::string n = limited ? "pvrs_limited" : "pvrs";
    SPH_CHECK(log().at_most(n + ": delta with the sign of p_L - p_R is kept (u* = 0.5 rho~ g dz / (Z_L + Z_R))",
                            rel(u_of(1.5, g * dz, 1, limited), 0.5 * hydro / Zs), 1e-9, "the pair dissipates: the term acts"));
    SPH_CHECK(log().at_most(n + ": delta against the sign of p_L - p_R is dropped (u* = 0)", std::fabs(u_of(0.5, g * dz, 1, limited)) / (hydro / Zs),
                            0.0, "the term would feed energy in: dropped exactly"));
    SPH_CHECK(log().at_most(n + ": with u_star_dp_limit = \"none\" it is kept (u* = -0.5 rho~ g dz / (Z_L + Z_R))",
                            rel(u_of(0.5, g * dz, 0, limited), -0.5 * hydro / Zs), 1e-9, "the paper's Eq. 4 form everywhere"));
    SPH_CHECK(log().at_most(n + ": without gravity the limit changes nothing (delta = p_L - p_R)",
                            std::fabs(u_of(0.5, 0.0, 1, limited) - u_of(0.5, 0.0, 0, limited)), 0.0, "dp * dp > 0: always kept"));
  }
  // over random pairs the kept term times (p_L - p_R) is never negative (the energy argument, exactly), and both
  // solvers' u* is (Z_L u_L + Z_R u_R + that term) / (Z_L + Z_R) to round-off
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0, worst_u = 0.0;
  int dropped = 0;
  for (int k = 0; k < 100000; ++k) {  // densities within 1e-7: p_L - p_R ~ 13 Pa, of the order of rho~ g dz (10 Pa)
    const FaceState Lk = state(kWater, 1000.0 * (1.0 + 1e-7 * U(rng)), U(rng)), Rk = state(kWater, 1000.0 * (1.0 + 1e-7 * U(rng)), U(rng));
    const double g_dr = g * dz * U(rng);
    const double r_t = 2.0 * Lk.rho * Rk.rho / (Lk.rho + Rk.rho);
    const PairGeometry geo = PairGeometry::with_inv_r(h, dz, 1.0 / dz, g_dr, 0.0, 1.0);
    const double zL = Lk.rho * Lk.c, zR = Rk.rho * Rk.c, dp = Lk.p - Rk.p;
    const double kept = u_star_dp_term(dp, r_t * g_dr, 1.0);
    dropped += kept == 0.0 ? 1 : 0;
    worst = std::min(worst, dp * kept);
    const double u_ref = (zL * Lk.u + zR * Rk.u + kept) / (zL + zR), u_scale = (std::fabs(zL * Lk.u) + std::fabs(zR * Rk.u) + std::fabs(kept)) / (zL + zR);
    for (const double u : {PvrsLimited{0.03}(Lk, Rk, geo).u_star, Pvrs{}(Lk, Rk, geo).u_star})
      worst_u = std::max(worst_u, std::fabs(u - u_ref) / u_scale);
  }
  SPH_CHECK(log().at_least("min over 1e5 random pairs of (p_L - p_R) delta_kept [Pa^2]", worst, 0.0,
                           "the kept term never has the opposite sign of p_L - p_R: its energy rate -K (p_L - p_R) delta is <= 0"));
  SPH_CHECK(log().at_most("max over the pairs of |u* - (Z_L u_L + Z_R u_R + delta_kept)/(Z_L + Z_R)| / scale", worst_u, 1e-13,
                          "both solvers use the kept term (round-off of the division-saving form)"));
  SPH_CHECK(log().at_least("fraction of the random pairs whose term is dropped", dropped / 1e5, 0.05,
                           "the sample must exercise both branches (densities chosen so that p_L - p_R ~ rho~ g dz)"));
}

BOOST_AUTO_TEST_CASE(registry_names) {
  SPH_CHECK(log().holds("pvrs_limited parses", parse_kind("pvrs_limited", "numerics.riemann") == Kind::pvrs_limited,
                        "named option"));
  SPH_CHECK(log().holds("central parses", parse_kind("central", "numerics.riemann") == Kind::central, "named option"));
  bool threw = false;
  try {
    parse_kind("roe", "numerics.riemann");
  } catch (const sph::InputError& e) {
    threw = std::string(e.what()).find("numerics.riemann") != std::string::npos;
  }
  SPH_CHECK(log().holds("unknown solver rejected with key named", threw, "bad input names the key and the allowed set"));
  const double p = visit(Choice{Kind::central, 0.03}, [](auto solver) {
    return solver(FaceState{1, 0, 2, 1}, FaceState{1, 0, 4, 1}, PairGeometry{1, 1}).p_star;
  });
  SPH_CHECK(log().near("visit dispatches central", p, 3.0, 0.0, "central p* = (p_L+p_R)/2"));
}
