//! \file test_wall_dummy.cpp
//! \brief The pressure a phase-k particle meets at a wall dummy, the three rules of numerics.dummy_pressure
//! (solver/physics/wall_dummy.hpp), on one dummy with one water and one air neighbour under gravity, against
//! Eq. 9 written out by hand: all_phases is Eq. 9 over both phases; per_phase is Eq. 9 over the particle's own
//! phase; per_phase_max is per_phase for the water and, for the air, the larger of its own Eq. 9 and the mean
//! pressure sum_f p_f W / sum_f W of all fluid neighbours (without the hydrostatic term).
#define BOOST_TEST_MODULE wall_dummy
#include "unit/test_support.hpp"

#include <algorithm>
#include <vector>

#include "physics/wall_dummy.hpp"

namespace {

using sph::Real;
using sph::Vec;
using sph::physics::DummyPressure;
using sph::test::log;

struct Setup {
  sph::Fluid<2> f;
  sph::Walls<2> w;
  sph::kernels::Gaussian<2> W{0.012};
  sph::CellList<2> cells{Vec<2>::Constant(-0.1), Vec<2>::Constant(0.1), 0.1};  // one cell holds both particles
  std::vector<sph::eos::Tait> eos{sph::eos::Tait(1000.0, 20.0, 7.0, true), sph::eos::Tait(1.0, 340.0, 1.4, true)};
  Vec<2> g{0.0, -9.81};
  Vec<2> x_w{0.0, 0.01}, x_a{0.012, 0.002};  // water above the dummy, air beside it
  Real p_w = 5000.0, p_a = 100.0, rho_w = 1000.0, rho_a = 1.0;
  Setup() {
    f.add(x_w, Vec<2>::Zero(), rho_w, rho_w * 1e-4, 0);
    f.add(x_a, Vec<2>::Zero(), rho_a, rho_a * 1e-4, 1);
    f.p = {p_w, p_a};
    cells.build(f.x);  // both in one cell: the stable sort keeps their order
    w.volume = 1e-4;
    w.add(Vec<2>::Zero(), 0);
    w.motions.emplace_back();
  }
  //! p_k of the dummy for phase k under `rule`
  Real meets(DummyPressure rule, int k) {
    sph::physics::wall_dummy_pressure(w, f, cells, W, g, eos, rule);
    return w.p_k[static_cast<std::size_t>(k)];
  }
};

BOOST_AUTO_TEST_CASE(the_three_rules_against_eq9_by_hand) {
  Setup s;
  const Real Ww = s.W.W(s.x_w.norm()), Wa = s.W.W(s.x_a.norm());
  BOOST_TEST_REQUIRE(Ww > 0.0);
  BOOST_TEST_REQUIRE(Wa > 0.0);
  // Eq. 9: p_d = [sum p_f W + g . sum rho_f (r_d - r_f) W] / sum W, r_d = 0
  const Real own_w = s.p_w + s.rho_w * s.g.dot(-s.x_w), own_a = s.p_a + s.rho_a * s.g.dot(-s.x_a);
  const Real all = (s.p_w * Ww + s.p_a * Wa + s.rho_w * Ww * s.g.dot(-s.x_w) + s.rho_a * Wa * s.g.dot(-s.x_a)) / (Ww + Wa);
  const Real mean = (s.p_w * Ww + s.p_a * Wa) / (Ww + Wa);
  const std::string why = "Eq. 9 over the neighbours the rule names, written out by hand (wall_dummy.hpp); round-off only";
  SPH_CHECK(log().near_rel("all_phases, water", s.meets(DummyPressure::all_phases, 0), all, 1e-12, why));
  SPH_CHECK(log().near_rel("all_phases, air", s.meets(DummyPressure::all_phases, 1), all, 1e-12, why));
  SPH_CHECK(log().near_rel("per_phase, water", s.meets(DummyPressure::per_phase, 0), own_w, 1e-12, why));
  SPH_CHECK(log().near_rel("per_phase, air", s.meets(DummyPressure::per_phase, 1), own_a, 1e-12, why));
  SPH_CHECK(log().near_rel("per_phase_max, water (as per_phase)", s.meets(DummyPressure::per_phase_max, 0), own_w, 1e-12, why));
  SPH_CHECK(log().near_rel("per_phase_max, air (the water-side mean pressure)", s.meets(DummyPressure::per_phase_max, 1),
                           std::max(own_a, mean), 1e-12, why));
  SPH_CHECK(log().holds("per_phase_max lifts the air here (mean " + std::to_string(mean) + " Pa > own " + std::to_string(own_a) + " Pa)",
                        mean > own_a, "the set-up must exercise the max: the water's 5 kPa against the air's 100 Pa"));
  s.f.p[0] = 0.0;  // water at zero pressure: the air's own value is the larger
  const Real mean0 = (s.p_a * Wa) / (Ww + Wa), own_a0 = own_a;
  SPH_CHECK(log().near_rel("per_phase_max, air above the mean (its own value kept)", s.meets(DummyPressure::per_phase_max, 1),
                           std::max(own_a0, mean0), 1e-12, why));
  SPH_CHECK(log().holds("the own value is the larger there", own_a0 > mean0, "the second set-up must take the other branch"));
}

}  // namespace
