//! \file test_config.cpp
//! \brief Unit tests of case-file validation: one test per rule (unknown keys, wrong types,
//! dx <= 0, h/dx out of range, CFL outside (0, 1], rho0/c0 <= 0, gamma <= 1, probes outside the domain,
//! no phase, unknown builder/option names), each rejected with an InputError naming the key; and a
//! randomized test that feeds 3000 mutated case files to the loader and asserts it never crashes or hangs.
#define BOOST_TEST_MODULE config
#include <random>
#include <string>

#include "core/error.hpp"
#include "run/case_spec.hpp"
#include "unit/test_support.hpp"

using sph::test::log;

namespace {
const std::string kValid = R"(
[case]
id = "t"
builder = "tank_2d"
dimension = 2
[[phase]]
name = "water"
rho0 = 1000.0
c0 = 14.0
gamma = 7.0
[numerics]
cfl = 0.25
h_over_dx = 1.2
[run]
t_end = 0.1
dx = 0.01
[domain]
min = [-0.1, -0.1]
max = [0.3, 0.4]
[geometry]
width = 0.2
water_depth = 0.2
[[probe]]
name = "p"
position = [0.1, 0.01]
)";

//! The message of the InputError thrown by parsing `text` with `overrides`, or "" if none was thrown.
std::string rejection(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    sph::run::parse_case(toml::parse(text), overrides, "test");
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

BOOST_AUTO_TEST_CASE(valid_case_is_accepted) {
  SPH_CHECK(log().holds("the reference case parses", rejection(kValid).empty(), "a valid case must not be rejected"));
}

BOOST_AUTO_TEST_CASE(one_rule_each) {
  struct Rule {
    std::string what, set, key;
  };
  const Rule rules[] = {
      {"unknown key", "numerics.cfll=0.2", "numerics.cfll"},
      {"unknown table", "physics.x=1", "physics"},
      {"wrong type", "run.dx=\"small\"", "run.dx"},
      {"dx <= 0", "run.dx=0.0", "run.dx"},
      {"dx < 0", "run.dx=-1e-3", "run.dx"},
      {"h/dx below range", "numerics.h_over_dx=0.5", "numerics.h_over_dx"},
      {"h/dx above range", "numerics.h_over_dx=4.0", "numerics.h_over_dx"},
      {"CFL = 0", "numerics.cfl=0.0", "numerics.cfl"},
      {"CFL > 1", "numerics.cfl=1.5", "numerics.cfl"},
      {"rho0 <= 0", "phase.water.rho0=0.0", "phase[0].rho0"},
      {"c0 <= 0", "phase.water.c0=-3.0", "phase[0].c0"},
      {"gamma <= 1", "phase.water.gamma=1.0", "phase[0].gamma"},
      {"t_end <= 0", "run.t_end=0.0", "run.t_end"},
      {"NaN value", "run.dx=nan", "run.dx"},
      {"probe outside the domain", "probe.p.position=[5.0, 0.0]", "probe \"p\""},
      {"unknown Riemann solver", "numerics.riemann=\"roe\"", "numerics.riemann"},
      {"unknown cut-off", "numerics.pressure_cutoff=\"air\"", "numerics.pressure_cutoff"},
      {"unknown kernel", "numerics.kernel=\"wendland\"", "numerics.kernel"},
      {"dimension out of range", "case.dimension=4", "case.dimension"},
      {"domain max <= min", "domain.max=[-0.2, 0.4]", "domain.max"},
      {"gravity of the wrong size", "gravity.g=[0.0]", "gravity.g"},
      {"unknown shifting model", "shifting.model=\"fickian\"", "shifting.model"},
      {"negative shift cap", "shifting.max_shift_over_dx=-0.1", "shifting.max_shift_over_dx"},
      {"unknown shifting density", "shifting.density=\"taylor\"", "shifting.density"},
      {"unknown shifting velocity", "shifting.velocity=\"mean\"", "shifting.velocity"},
      {"splash above the candidate screen", "free_surface.splash_lambda=0.9", "free_surface.splash_lambda"},
      {"unknown dummy-pressure rule", "numerics.dummy_pressure=\"mixed\"", "numerics.dummy_pressure"},
      {"unknown u* pressure term", "numerics.u_star_dp=\"balanced\"", "numerics.u_star_dp"},
      {"the replaced well_balanced key", "numerics.well_balanced=true", "numerics.u_star_dp"},
      {"unknown limit of the u* pressure term", "numerics.u_star_dp_limit=\"always\"", "numerics.u_star_dp_limit"},
      {"probe with both at and position", "probe.p.at=\"P1\"", "probe[0].at"},
      {"negative sensor diameter", "probe.p.diameter=-0.01", "probe[0].diameter"},
      {"sensor diameter without a normal", "probe.p.diameter=0.01", "probe[0].normal"},
      {"sensor normal without a diameter", "probe.p.normal=[0.0, 1.0]", "probe[0].normal"},
  };
  for (const auto& r : rules) {
    const std::string msg = rejection(kValid, {r.set});
    SPH_CHECK(log().holds("rejects " + r.what + " (--set " + r.set + ") naming " + r.key,
                          !msg.empty() && msg.find(r.key) != std::string::npos,
                          "bad input gets one message naming the key; got: " + (msg.empty() ? "accepted" : msg)));
  }
  {
    const std::vector<std::string> one_d{"case.dimension=1", "domain.min=[-0.1]", "domain.max=[0.3]", "probe.p.position=[0.1]"};
    std::vector<std::string> shifted = one_d;
    shifted.push_back("shifting.model=\"multiphase\"");
    const std::string ok = rejection(kValid, one_d), msg = rejection(kValid, shifted);
    SPH_CHECK(log().holds("rejects shifting in 1D naming shifting.model", ok.empty() && msg.find("shifting.model") != std::string::npos,
                          "the free-surface detection is 2D/3D only; the 1D case itself must parse (got: " + (ok.empty() ? msg : ok) + ")"));
  }
  const std::string no_phase = rejection(R"([case]
id = "t"
builder = "tank_2d"
dimension = 2
[run]
t_end = 1.0
dx = 0.01
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
)");
  SPH_CHECK(log().holds("rejects a case without [[phase]]", no_phase.find("[[phase]]") != std::string::npos,
                        "empty phases are an error; got: " + no_phase));
  {
    std::string five = kValid;
    for (int k = 1; k < 5; ++k)
      five += "[[phase]]\nname = \"ph" + std::to_string(k) + "\"\nrho0 = 1.0\nc0 = 30.0\ngamma = 1.4\n";
    const std::string msg = rejection(five);
    SPH_CHECK(log().holds("rejects five phases naming [[phase]]", msg.find("[[phase]]") != std::string::npos && msg.find("at most 4") != std::string::npos,
                          "the dummy-pressure sweep keeps fixed-size per-phase sums (kMaxPhases = 4); got: " + (msg.empty() ? "accepted" : msg)));
  }
}

BOOST_AUTO_TEST_CASE(mutated_case_files_never_crash) {
  // 3000 random byte mutations of the valid case: every outcome must be "accepted" or an InputError or a
  // TOML parse error; any other exception, a crash or a hang fails the test.
  std::mt19937_64 rng(20261213);
  const std::string alphabet = "0123456789.-+eE[]{}=,\"# \nabcxyz_";
  long accepted = 0, rejected = 0, other = 0;
  for (int it = 0; it < 3000; ++it) {
    std::string text = kValid;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % text.size();
      switch (rng() % 3) {
        case 0: text[pos] = alphabet[rng() % alphabet.size()]; break;
        case 1: text.erase(pos, 1 + rng() % 5); break;
        default: text.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
      }
    }
    try {
      sph::run::parse_case(toml::parse(text), {}, "fuzz");
      ++accepted;
    } catch (const toml::parse_error&) {
      ++rejected;
    } catch (const sph::InputError&) {
      ++rejected;
    } catch (...) {
      ++other;
    }
  }
  SPH_CHECK(log().at_most("mutated case files ending in an unexpected exception", static_cast<double>(other), 0.0,
                          "the loader never crashes; accepted " + std::to_string(accepted) + ", rejected " +
                              std::to_string(rejected) + " of 3000"));
}
