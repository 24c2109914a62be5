//! \file error.hpp
//! \brief Error types: InputError (bad user input, exit code 2), RunError (a failing run, exit code 3) and
//! Interrupted (a validation driver whose run stopped with a checkpoint on a signal or --wall-time: exit code 5;
//! the same command continues it).
//! Messages name the key or argument, the value given and what is allowed.
#pragma once

#include <stdexcept>
#include <string>

namespace sph {

//! Bad input: a case-file key, a CLI argument, a malformed value. The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! A run that cannot continue (NaN, particle out of domain, dt collapse). Exit code 3.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! A run of a multi-run driver (validate-case, flat-plate-study, panel-study) was interrupted (SIGINT, SIGTERM,
//! --wall-time) and left a checkpoint: the driver stops before analysing a partial run. Exit code 5.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sph
