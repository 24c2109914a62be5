//! \file table_reader.hpp
//! \brief Typed, validated reading of a TOML table: every key read is remembered, finish() rejects the
//! keys nobody read (typos), and each getter checks type and range and throws InputError naming the
//! full key, the value and what is allowed.
#pragma once

#include <toml++/toml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace sph::io {

//! One key as a reader reads it: its dotted path, type, default ("required" when none) and allowed values.
//! `slamsph keys` documents the case file from these (docs/user/case-file.md).
struct KeyUse {
  std::string path, type, fallback, allowed;
};
using KeyLog = std::vector<KeyUse>;

class TableReader {
 public:
  //! `prefix` is the dotted path of the table ("numerics", "phase[1]"), used in messages; every key read is
  //! noted in `log` when one is given.
  TableReader(const toml::table& table, std::string prefix, KeyLog* log = nullptr);

  bool has(const std::string& key) const;
  //! A real number (integers accepted) in [lo, hi] (or (lo, hi] with lo_open).
  Real real(const std::string& key, std::optional<Real> fallback, Real lo, Real hi, bool lo_open = false);
  long integer(const std::string& key, std::optional<long> fallback, long lo, long hi);
  bool boolean(const std::string& key, std::optional<bool> fallback);
  std::string string(const std::string& key, std::optional<std::string> fallback);
  //! A string from a fixed set of names.
  std::string choice(const std::string& key, std::optional<std::string> fallback, const std::vector<std::string>& allowed);
  //! An array of `n` reals (n = dimension), each in [lo, hi].
  std::vector<Real> reals(const std::string& key, std::optional<std::vector<Real>> fallback, std::size_t n, Real lo,
                          Real hi);
  //! An array of reals of any length (possibly empty), each in [lo, hi].
  std::vector<Real> real_list(const std::string& key, std::optional<std::vector<Real>> fallback, Real lo = -1e6,
                              Real hi = 1e6);
  //! An array of names, each from `allowed` (empty: any string).
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& fallback,
                                   const std::vector<std::string>& allowed);
  //! A sub-table (required unless optional); the returned reader shares nothing with this one.
  const toml::table* table(const std::string& key, bool required);
  //! An array of tables (e.g. [[phase]]); empty when absent.
  std::vector<const toml::table*> tables(const std::string& key);
  //! Throws InputError listing every key of this table that was never read.
  void finish() const;

  std::string path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  KeyLog* key_log() const { return log_; }

 private:
  const toml::node* get(const std::string& key);
  std::string read_string(const std::string& key, const std::optional<std::string>& fallback);
  void note(const std::string& key, std::string type, std::string fallback, std::string allowed);
  const toml::table& table_;
  std::string prefix_;
  KeyLog* log_;
  std::set<std::string> read_;
};

//! Applies one override "dotted.key=value" to `root`. The value is parsed as TOML (numbers, booleans,
//! quoted strings, arrays); an unparsable value is taken as a bare string. Array-of-table elements are
//! addressed by index or by their `name` key: phase.water.c0=340 or phase.0.c0=340.
void apply_override(toml::table& root, const std::string& assignment);

//! 64-bit FNV-1a hash of a text, as 16 hex digits (the configuration hash of run.json).
std::string fnv1a_hex(const std::string& text);

}  // namespace sph::io
