//! \file validate_compare.hpp
//! \brief What a numerical option changes in a validation case: a `[[compare]]` table of checks.toml names a variant
//! (--set overrides on top of the tier's), probe series and a window; validate-case runs it (cached like the main run)
//! and writes per series the peak, its time, the impulse and the noise of both runs (compare_<name>.dat, .tex) and the
//! variant's curve (sim_<series>_<name>.dat). Noise = RMS over the window of P - box_average(P, noise_width): the
//! content faster than 1/noise_width. Measurements for the report, not checks.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "app/validate_data.hpp"
#include "run/case_spec.hpp"
#include "run/runner.hpp"

namespace sph::app::validate {

struct CachedRun {
  bool ok = false;        //!< completed (fresh or cached)
  bool reused = false;
  std::string status, message, hash;
};
//! Runs `spec` into `run_dir` unless its run.json shows the same configuration hash (then reuses it).
CachedRun run_cached(const run::CaseSpec& spec, const std::filesystem::path& run_dir, run::RunOptions opt);

//! A probe series of the main run, scaled (T, P).
struct ScaledProbe {
  std::string probe;
  Curve sim;
};

//! Runs and measures every [[compare]] table of `checks` (see the file comment).
void compare_variants(const std::vector<const toml::table*>& tables, const std::string& case_file,
                      const std::vector<std::string>& tier_overrides, const std::map<std::string, ScaledProbe>& base,
                      double t_scale, double p_scale, const std::filesystem::path& out, const run::RunOptions& opt);

}  // namespace sph::app::validate
