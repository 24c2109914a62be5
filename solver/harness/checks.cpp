//! \file checks.cpp
//! \brief Check records (see checks.hpp): evaluation helpers and the tab-separated record files.
#include "harness/checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sph::harness {

namespace {
std::string clean(std::string s) {
  for (char& ch : s)
    if (ch == '\t' || ch == '\n' || ch == '\r') ch = ' ';
  return s;
}
}  // namespace

std::string fmt(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

CheckLog::CheckLog(std::string suite) : suite_(std::move(suite)) {}

CheckLog::~CheckLog() { flush(); }

bool CheckLog::add(CheckRecord r) {
  r.suite = suite_;
  records_.push_back(std::move(r));
  return records_.back().pass;
}

bool CheckLog::at_most(const std::string& check, double measured, double bound, const std::string& reason) {
  return add({suite_, check, measured, "<= " + fmt(bound), std::isfinite(measured) && measured <= bound, reason});
}

bool CheckLog::at_least(const std::string& check, double measured, double bound, const std::string& reason) {
  return add({suite_, check, measured, ">= " + fmt(bound), std::isfinite(measured) && measured >= bound, reason});
}

bool CheckLog::near(const std::string& check, double measured, double expected, double tol,
                    const std::string& reason) {
  const bool ok = std::isfinite(measured) && std::fabs(measured - expected) <= tol;
  return add({suite_, check, measured, fmt(expected, 10) + " +- " + fmt(tol, 3), ok, reason});
}

bool CheckLog::near_rel(const std::string& check, double measured, double expected, double rel_tol,
                        const std::string& reason) {
  const bool ok = std::isfinite(measured) && std::fabs(measured - expected) <= rel_tol * std::fabs(expected);
  return add({suite_, check, measured, fmt(expected, 10) + " (rel " + fmt(rel_tol, 3) + ")", ok, reason});
}

bool CheckLog::within(const std::string& check, double measured, double lo, double hi, const std::string& reason) {
  const bool ok = std::isfinite(measured) && measured >= lo && measured <= hi;
  return add({suite_, check, measured, "in [" + fmt(lo) + ", " + fmt(hi) + "]", ok, reason});
}

bool CheckLog::holds(const std::string& check, bool ok, const std::string& reason) {
  return add({suite_, check, ok ? 1.0 : 0.0, "true", ok, reason});
}

bool CheckLog::precondition(const std::string& check, bool ok, const std::string& reason) {
  CheckRecord r{suite_, check, ok ? 1.0 : 0.0, "true", ok, reason};
  r.precondition = true;
  return add(std::move(r));
}

int CheckLog::failures() const {
  int n = 0;
  for (const auto& r : records_) n += r.pass ? 0 : 1;
  return n;
}

void CheckLog::flush() {
  if (written_ == records_.size()) return;
  const char* dir = std::getenv("SLAMSPH_CHECK_DIR");
  if (dir == nullptr || *dir == '\0') {
    written_ = records_.size();
    return;
  }
  std::filesystem::create_directories(dir);
  std::ofstream out(std::filesystem::path(dir) / (suite_ + ".tsv"), std::ios::app);
  for (; written_ < records_.size(); ++written_) {
    const auto& r = records_[written_];
    out << clean(r.suite) << '\t' << clean(r.check) << '\t' << fmt(r.measured, 10) << '\t' << clean(r.expected)
        << '\t' << (r.pass ? "PASS" : "FAIL") << '\t' << clean(r.reason) << '\t'
        << (r.precondition ? "precondition" : "comparison") << '\n';
  }
}

std::vector<CheckRecord> read_records(const std::string& dir) {
  std::vector<CheckRecord> out;
  if (!std::filesystem::is_directory(dir)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".tsv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      std::vector<std::string> col;
      std::stringstream ss(line);
      std::string item;
      while (std::getline(ss, item, '\t')) col.push_back(item);
      if (col.size() < 6) continue;
      CheckRecord r;
      r.suite = col[0];
      r.check = col[1];
      r.measured = std::strtod(col[2].c_str(), nullptr);
      r.expected = col[3];
      r.pass = col[4] == "PASS";
      r.reason = col[5];
      r.precondition = col.size() > 6 && col[6] == "precondition";
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace sph::harness
