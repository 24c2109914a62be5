//! \file setup_check.hpp
//! \brief check_setup: a case's initial state built as its run would build it, without a time step, so that a
//! validation configuration nobody has run yet (a paper tier hours long) is known to start: the builder's
//! scene, the probes' named points, and the set-up checks of Simulation (walls inside [domain], bodies clear
//! of the walls, a finite initial state). `--setup-only` of the study drivers.
#pragma once

#include <string>

#include "run/case_spec.hpp"

namespace sph::app {

//! Builds the initial state of `spec`; throws InputError as the run would (the same message). Returns a
//! one-line description: the particle counts.
std::string check_setup(const run::CaseSpec& spec);

}  // namespace sph::app
