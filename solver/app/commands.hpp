//! \file commands.hpp
//! \brief The CLI subcommands of `slamsph`. Each takes the arguments after its name and returns the
//! process exit code (0 ok, 1 check failures, 2 bad input, 3 failed run).
#pragma once

#include <string>
#include <vector>

namespace sph::app {

using Args = std::vector<std::string>;

//! `slamsph riemann`: exact Riemann solution (Tait|Tait or ideal gas), JSON star state, optional CSV sample.
int run_riemann(const Args& args);
//! `slamsph run CASE.toml -o DIR [--set key=value] [--threads N]`: runs one case.
int run_run(const Args& args);
//! `slamsph checks-summary DIR [--tex FILE] [--ctest-failed FILE]`: collects check records, prints
//! "verify: N passed, N failed" and writes the LaTeX summary table.
int run_checks_summary(const Args& args);
//! `slamsph validate-case DIR [--tier default|paper] --out OUT [--threads N]`: runs a validation case
//! (cached by configuration hash) and evaluates DIR/checks.toml into check records and data files.
int run_validate_case(const Args& args);
//! `slamsph flat-plate-study DIR --tier default|paper --out OUT`: the flat-plate validation study.
int run_flat_plate_study(const Args& args);
int run_panel_study(const Args& args);
//! `slamsph study DIR [--list | --unit U | --collect | --record | --restore]`: any validation study folder.
int run_study(const Args& args);
//! `slamsph keys [--markdown] [--check PAGE]`: every case-file key as the readers check it (docs/user/case-file.md).
int run_keys(const Args& args);

}  // namespace sph::app
