//! \file run_summary.hpp
//! \brief summary.json of a completed run: for every signal of probes.csv and
//! bodies.csv (probe pressures, each body's F_x, F_y per metre, torque, F_y total) its peak, time of
//! peak, impulse, 10-90 % rise time and width at half maximum (validate::pulse), on the raw clock and,
//! when the builder defined the points "lowest" (on the first body) and "water_level", relative to
//! the impact instant t0 at which the lowest point reaches the water level (cases.md convention).
#pragma once

#include <string>

namespace sph::app {

//! Reads OUT/{probes,bodies,points}.csv (those present) and writes OUT/summary.json.
void write_run_summary(const std::string& out_dir);

}  // namespace sph::app
