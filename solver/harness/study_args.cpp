//! \file study_args.cpp
//! \brief parse_study_args (see study_args.hpp).
#include "harness/study_args.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "io/table_reader.hpp"

namespace sph::harness {

StudyArgs parse_study_args(int argc, char** argv, const std::string& name) {
  StudyArgs a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--out") a.out = argv[i + 1];
    else if (k == "--case-dir") a.case_dir = argv[i + 1];
    else throw InputError("unknown option '" + k + "' (usage: study_" + name + " --out DIR --case-dir DIR)");
  }
  if (a.out.empty() || a.case_dir.empty()) throw InputError("usage: study_" + name + " --out DIR --case-dir DIR");
  std::filesystem::create_directories(a.out);
  const std::string path = (std::filesystem::path(a.case_dir) / "checks.toml").string();
  try {
    a.checks = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ": " + std::string(e.description()));
  }
  return a;
}

Bound read_bound(const toml::table& table, const std::string& path, const std::string& key) {
  io::TableReader r(table, path);
  io::TableReader b(*r.table(key, true), r.path(key));
  Bound out{b.real("max", std::nullopt, 0, 1e9), b.string("why", std::nullopt)};
  b.finish();
  return out;
}

MinBound read_min_bound(const toml::table& table, const std::string& path, const std::string& key) {
  io::TableReader r(table, path);
  io::TableReader b(*r.table(key, true), r.path(key));
  MinBound out{b.real("min", std::nullopt, -1e9, 1e9), b.string("why", std::nullopt)};
  b.finish();
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace sph::harness
