//! \file runner.hpp
//! \brief run_case: the one code path of `slamsph run` and of every study: build the scene, step to
//! t_end, write probes (probes.csv), snapshots (HDF5 + XDMF), config.resolved.toml and run.json
//! (status running/completed/failed, git sha, configuration hash, threads, timings), print progress.
#pragma once

#include <string>

#include "run/case_spec.hpp"

namespace sph::run {

struct RunOptions {
  std::string out_dir;  //!< output folder (created)
  int threads = 0;      //!< OpenMP threads; 0: the OpenMP default
  bool quiet = false;   //!< no progress lines
  std::string restart;  //!< checkpoint to continue from ("" : start at t = 0)
  double wall_time = 0; //!< > 0: write a checkpoint and stop (exit 0) after this many wall-clock seconds
  long stop_after_steps = 0;  //!< > 0: write a checkpoint and stop after this step (tests)
};

struct RunSummary {
  std::string status;   //!< "completed", "interrupted" (checkpoint written) or "failed"
  std::string checkpoint;  //!< the checkpoint written when interrupted
  long steps = 0;
  Real t = 0;
  double wall_seconds = 0;
  Index particles = 0;
};

//! The whole text of a file ("" when it cannot be read).
std::string read_text(const std::string& path);
//! Whether the run in `dir` can be reused (automan-style cache): "completed" when its run.json has this
//! configuration hash, "failed" when it failed with this hash and this binary's git sha (a deterministic
//! failure of the same engine), "" otherwise (run again).
std::string cached_run_status(const std::string& dir, const std::string& config_hash);
//! The checkpoint an interrupted run in `dir` left (run.json: same configuration hash, status "interrupted",
//! the same solver hash as this build, i.e. the same numerics: kSolverHash of version.hpp; the file present),
//! or "" (with a note on standard output when only the solver hash differs).
std::string resumable_checkpoint(const std::string& dir, const std::string& config_hash);
//! For the validation drivers: runs `spec` into opt.out_dir, continuing from the checkpoint of an interrupted
//! run of the same configuration there (resumable_checkpoint); throws Interrupted (naming the checkpoint and
//! the way to continue) when this run is interrupted in turn, so that no partial run is analysed.
RunSummary run_resumable(const CaseSpec& spec, RunOptions opt, const std::string& what);

//! Runs the case; on a failing run (RunError) writes the last snapshot and run.json with status
//! "failed", then rethrows.
RunSummary run_case(const CaseSpec& spec, const RunOptions& options);

}  // namespace sph::run
