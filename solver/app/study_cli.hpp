//! \file study_cli.hpp
//! \brief The command line shared by the validation drivers (validate-case, flat-plate-study,
//! panel-study): DIR, --tier default|paper, --out OUT, --threads N, --wall-time S, --quiet, plus a driver's
//! own value options and flags; every bad argument is an InputError naming it.
#pragma once

#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "run/runner.hpp"

namespace sph::app {

//! The value of --threads: an integer from 1 to 1024 (InputError naming the value otherwise).
int parse_threads(const std::string& v);
//! The value of --wall-time: seconds > 0 or HH:MM:SS (InputError naming the value otherwise).
double parse_wall_time(const std::string& v);

struct StudyCli {
  std::string dir, tier = "default", out;
  int threads = 0;  //!< 0: OpenMP's default
  double wall_time = 0;  //!< --wall-time S (> 0): the runs stop with a checkpoint S seconds after the driver started
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  bool quiet = false, help = false;
  std::map<std::string, std::string> values;  //!< the driver's own value options (e.g. --point)
  std::set<std::string> flags;                //!< the driver's own flags given (e.g. --collect)
  //! The options of one run into out_dir: threads, quiet, and what is left of --wall-time.
  run::RunOptions run_options(const std::string& out_dir) const;
};

//! Parses `args`; `value_options` and `flag_options` are the driver's own (with their dashes).
//! With --help only `help` is set; otherwise DIR is required and --tier checked.
StudyCli parse_study_cli(const Args& args, const std::string& command, const std::vector<std::string>& value_options = {},
                         const std::vector<std::string>& flag_options = {});

}  // namespace sph::app
