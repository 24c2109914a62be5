//! \file baseline.cpp
//! \brief Reading the expected-results baseline and comparing check records with it (see baseline.hpp).
#include "harness/baseline.hpp"

#include <toml++/toml.h>

#include <filesystem>

#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::harness {

Baseline read_baseline(const std::string& path, const std::string& tier) {
  if (!std::filesystem::exists(path)) throw InputError("the baseline " + path + " does not exist");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ": " + std::string(e.description()));
  }
  Baseline b{path, tier, {}, {}};
  io::TableReader top(root, "");
  const toml::table* t = top.table(tier, false);
  if (t == nullptr) throw InputError(path + ": [" + tier + "] is missing: the baseline has no entry for tier " + tier);
  io::TableReader r(*t, tier);
  if (const toml::table* counts = r.table("records", true)) {
    for (const auto& [k, v] : *counts) {
      const auto n = v.value<int64_t>();
      if (!n || *n < 1)
        throw InputError(path + ": " + tier + ".records." + std::string(k.str()) + " must be a positive integer (records the suite writes)");
      b.records[std::string(k.str())] = static_cast<int>(*n);
    }
  }
  const auto known = r.tables("known_failure");
  for (std::size_t i = 0; i < known.size(); ++i) {
    io::TableReader k(*known[i], tier + ".known_failure[" + std::to_string(i) + "]");
    KnownFailure f{k.string("suite", std::nullopt), k.string("check", std::nullopt), k.string("reason", std::nullopt),
                   k.string("page", std::nullopt)};
    k.finish();
    const std::string file = f.page.substr(0, f.page.find('#'));
    if (!std::filesystem::exists(std::filesystem::path(path).parent_path().parent_path() / file))
      throw InputError(path + ": " + k.path("page") + " = \"" + f.page + "\" names no file of the repository");
    b.known.push_back(std::move(f));
  }
  r.finish();
  return b;
}

namespace {
//! A record is the listed check when its name is the listed one or begins with it and " (" (measured values).
bool names(const KnownFailure& k, const CheckRecord& r) {
  return k.suite == r.suite && (r.check == k.check || r.check.rfind(k.check + " (", 0) == 0);
}
}  // namespace

const KnownFailure* BaselineVerdict::known_of(const CheckRecord& r) const {
  if (baseline == nullptr) return nullptr;
  for (const auto& k : baseline->known)
    if (names(k, r)) return &k;
  return nullptr;
}

BaselineVerdict compare_with_baseline(const std::vector<CheckRecord>& records, const Baseline& b, bool partial) {
  BaselineVerdict v;
  v.baseline = &b;
  std::map<std::string, int> count;
  for (const auto& r : records) {
    ++count[r.suite];
    const KnownFailure* k = v.known_of(r);
    if (!r.pass && k != nullptr) ++v.known;
    else if (!r.pass) v.unexpected.push_back("failed: " + r.suite + ": " + r.check + " (not a known failure of " + b.path + ")");
    else if (k != nullptr) v.unexpected.push_back("fixed: " + r.suite + ": " + r.check + " passes: update the baseline " + b.path);
  }
  for (const auto& k : b.known)
    if (count.count(k.suite)) {
      bool seen = false;
      for (const auto& r : records) seen = seen || names(k, r);
      if (!seen) v.unexpected.push_back("missing: " + k.suite + ": " + k.check + " (a known failure of the baseline, not recorded)");
    }
  for (const auto& [suite, n] : count) {
    const auto it = b.records.find(suite);
    if (it == b.records.end()) v.unexpected.push_back("new suite: " + suite + " (" + std::to_string(n) + " records; not in the baseline)");
    else if (it->second != n)
      v.unexpected.push_back("count: " + suite + " wrote " + std::to_string(n) + " records, the baseline lists " + std::to_string(it->second));
  }
  if (!partial)
    for (const auto& [suite, n] : b.records)
      if (!count.count(suite)) v.unexpected.push_back("not run: " + suite + " (the baseline lists " + std::to_string(n) + " records)");
  return v;
}

}  // namespace sph::harness
