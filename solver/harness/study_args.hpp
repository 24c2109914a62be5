//! \file study_args.hpp
//! \brief The common entry of every verification study executable: `study_<name> --out DIR --case-dir DIR`
//! (CTest passes both), the output folder created and the study's checks.toml parsed.
#pragma once

#include <toml++/toml.h>

#include <string>

namespace sph::harness {

struct StudyArgs {
  std::string out;       //!< output folder (created)
  std::string case_dir;  //!< verification/<name>/ (case files, checks.toml)
  toml::table checks;    //!< the parsed case_dir/checks.toml
};

//! A bound from checks.toml: a table { max = ..., why = "..." }.
struct Bound {
  double max;
  std::string why;
};

//! A lower bound from checks.toml: a table { min = ..., why = "..." }.
struct MinBound {
  double min;
  std::string why;
};

//! `s` as one word of a POSIX shell command line (single-quoted), for the studies that run the slamsph executable.
std::string shell_quote(const std::string& s);

//! Parses the arguments, creates `out`, reads checks.toml; throws InputError with the usage line.
StudyArgs parse_study_args(int argc, char** argv, const std::string& name);

//! Reads the bound table `key` of `table` (dotted path `path` for messages); unknown keys rejected.
Bound read_bound(const toml::table& table, const std::string& path, const std::string& key);
MinBound read_min_bound(const toml::table& table, const std::string& path, const std::string& key);

}  // namespace sph::harness
