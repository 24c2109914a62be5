//! \file baseline.hpp
//! \brief The expected-results baseline of a check suite set (validation/expected.toml): per tier, how many
//! records each suite writes and which checks are known failures (with the reason and the page explaining
//! them). Comparing the records with it separates known failures from unexpected results.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/checks.hpp"

namespace sph::harness {

struct KnownFailure {
  std::string suite, check;  //!< a record matches when its name is `check` or begins with `check` + " ("
  std::string reason;  //!< why it fails
  std::string page;    //!< the document that explains it (a path in the repository, optionally #anchor)
};

struct Baseline {
  std::string path, tier;
  std::map<std::string, int> records;  //!< suite -> number of check records it writes at this tier
  std::vector<KnownFailure> known;
};

//! Reads the table [TIER] of the baseline file (InputError naming the key when malformed or absent).
Baseline read_baseline(const std::string& path, const std::string& tier);

struct BaselineVerdict {
  int known = 0;                        //!< failed records listed as known failures
  std::vector<std::string> unexpected;  //!< one line per unexpected result
  const KnownFailure* known_of(const CheckRecord& r) const;
  const Baseline* baseline = nullptr;
};

//! Compares the records with the baseline. Unexpected: a failure not listed; a listed failure that passes
//! ("fixed: update the baseline"); a suite with another number of records than listed, or not listed; a
//! listed suite that wrote nothing (unless `partial`: only some suites were run).
BaselineVerdict compare_with_baseline(const std::vector<CheckRecord>& records, const Baseline& b, bool partial);

}  // namespace sph::harness
