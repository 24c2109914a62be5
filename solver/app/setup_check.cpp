//! \file setup_check.cpp
//! \brief check_setup (see setup_check.hpp).
#include "app/setup_check.hpp"

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "time/simulation.hpp"

namespace sph::app {

namespace {
template <int D>
std::string check_setup_d(const run::CaseSpec& spec) {
  Scene<D> scene = cases::build_scene<D>(spec);
  cases::probe_positions<D>(spec, scene);  // a named probe point must be one of the builder's (as run_case requires)
  const Simulation<D> sim(spec, std::move(scene));
  return std::to_string(sim.fluid().n_local) + " fluid and " + std::to_string(sim.walls().size()) + " wall particles at dx = " +
         std::to_string(spec.run.dx) + " m";
}
}  // namespace

std::string check_setup(const run::CaseSpec& spec) {
  switch (cases::builder_dimension(spec.builder, spec.dim)) {
    case 1: return check_setup_d<1>(spec);
    case 2: return check_setup_d<2>(spec);
    default: return check_setup_d<3>(spec);
  }
}

}  // namespace sph::app
