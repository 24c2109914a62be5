//! \file run_cmd.cpp
//! \brief `slamsph run CASE.toml -o DIR [--set key=value ...] [--threads N] [--quiet]`: runs one case.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/run_summary.hpp"
#include "app/study_cli.hpp"
#include "core/error.hpp"
#include "run/runner.hpp"

namespace sph::app {

int run_run(const Args& args) {
  std::string case_file, out_dir;
  std::vector<std::string> overrides;
  run::RunOptions opt;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto value = [&](const std::string& o) {
      if (i + 1 >= args.size()) throw InputError(o + " needs a value");
      return args[++i];
    };
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << "usage: slamsph run CASE.toml -o DIR [--set key=value ...] [--threads N] [--quiet]\n"
                   "                   [--wall-time SECONDS|HH:MM:SS] [--restart DIR/checkpoint_NNNNNN.h5]\n"
                   "  writes DIR/config.resolved.toml, run.json, probes.csv, particles_NNNNNN.h5 + particles.xdmf;\n"
                   "  SIGINT/SIGTERM or --wall-time write DIR/checkpoint_NNNNNN.h5 and stop (exit 0); --restart continues\n"
                   "  bit-identically (same case file, --set options and thread count)\n";
      return 0;
    } else if (a == "-o" || a == "--out") out_dir = value(a);
    else if (a == "--set") overrides.push_back(value(a));
    else if (a == "--threads") opt.threads = parse_threads(value(a));
    else if (a == "--quiet" || a == "-q") opt.quiet = true;
    else if (a == "--restart") opt.restart = value(a);
    else if (a == "--wall-time") opt.wall_time = parse_wall_time(value(a));
    else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "' (see slamsph run --help)");
    else if (case_file.empty()) case_file = a;
    else throw InputError("unexpected argument '" + a + "'");
  }
  if (case_file.empty()) throw InputError("missing CASE.toml (see slamsph run --help)");
  if (out_dir.empty()) throw InputError("missing -o DIR (the output folder)");
  const run::CaseSpec spec = run::load_case(case_file, overrides);
  opt.out_dir = out_dir;
  if (run::run_case(spec, opt).status == "completed") write_run_summary(out_dir);
  return 0;
}

}  // namespace sph::app
