//! \file main.cpp
//! \brief slamsph command-line entry point: dispatches to the subcommands of commands.hpp and maps
//! errors to exit codes (InputError -> 2, RunError -> 3, Interrupted -> 5). No exit() below main.
#include <gsl/gsl_errno.h>

#include <cstring>
#include <exception>
#include <iostream>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "version.hpp"

namespace {

constexpr const char* kUsage =
    "usage: slamsph <command> [options]\n"
    "commands:\n"
    "  run             run a case: slamsph run CASE.toml -o DIR [--set key=value] [--threads N]\n"
    "  riemann         exact Riemann solution for Tait (barotropic) or ideal-gas fluids\n"
    "  checks-summary  collect verification check records into the summary table\n"
    "  flat-plate-study  the flat-plate validation (air vs no air, lengths, ladder)\n"
    "  panel-study     an insulation-panel study: run its points (one process each, or all), collect the checks\n"
    "  validate-case   run a validation case and evaluate its checks: slamsph validate-case DIR --out OUT\n"
    "  study           any validation study folder: --list its units, --unit U runs one, --collect the checks\n"
    "  keys            every case-file key: type, default, allowed values, unit, meaning (--markdown: the reference page)\n"
    "  version         print the version, the git sha and the solver hash (the numerics: solver/ outside app/, harness/)\n"
    "Run 'slamsph <command> --help' for the options of a command.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  gsl_set_error_handler_off();  // GSL errors come back as codes, never abort()
  const std::string command = argv[1];
  const sph::app::Args args(argv + 2, argv + argc);
  try {
    if (command == "run") return sph::app::run_run(args);
    if (command == "riemann") return sph::app::run_riemann(args);
    if (command == "checks-summary") return sph::app::run_checks_summary(args);
    if (command == "validate-case") return sph::app::run_validate_case(args);
    if (command == "flat-plate-study") return sph::app::run_flat_plate_study(args);
    if (command == "panel-study") return sph::app::run_panel_study(args);
    if (command == "keys") return sph::app::run_keys(args);
    if (command == "study") return sph::app::run_study(args);
    if (command == "version") {
      std::cout << "slamsph " << sph::kVersion << " git " << sph::kGitSha << (sph::kGitDirty ? " (dirty)" : "") << " solver_hash " << sph::kSolverHash << "\n";
      return 0;
    }
    std::cerr << "slamsph: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const sph::InputError& e) {
    std::cerr << "slamsph " << command << ": error: " << e.what() << "\n";
    return 2;
  } catch (const sph::RunError& e) {
    std::cerr << "slamsph " << command << ": run failed: " << e.what() << "\n";
    return 3;
  } catch (const sph::Interrupted& e) {
    std::cerr << "slamsph " << command << ": " << e.what() << "\n";
    return 5;
  } catch (const std::exception& e) {
    std::cerr << "slamsph " << command << ": internal error: " << e.what() << "\n";
    return 4;
  }
}
