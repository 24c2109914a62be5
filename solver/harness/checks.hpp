//! \file checks.hpp
//! \brief Check records: every verification check states its measured value, the expected value or bound, the verdict
//! and the reason. One tab-separated line each, appended to $SLAMSPH_CHECK_DIR/<suite>.tsv (when set), collected by
//! `slamsph checks-summary` into the report's summary and the line "verify: N passed, N failed". Columns: suite, check,
//! measured, expected, verdict (PASS|FAIL), reason, kind (comparison|precondition: "the run completed", tallied apart).
#pragma once

#include <string>
#include <vector>

namespace sph::harness {

struct CheckRecord {
  std::string suite;     //!< test or study name (the CTest name)
  std::string check;     //!< short id of the check
  double measured = 0;   //!< the measured number
  std::string expected;  //!< e.g. "<= 1e-10", "2.0 +- 0.2", "0.30313 (rel 1e-5)"
  bool pass = false;
  std::string reason;    //!< why this bound: the source of the expected value
  bool precondition = false;  //!< a condition of the comparisons (a run completed), not a comparison itself
};

//! Collects records of one suite and writes them to the check directory.
class CheckLog {
 public:
  explicit CheckLog(std::string suite);
  ~CheckLog();
  CheckLog(const CheckLog&) = delete;
  CheckLog& operator=(const CheckLog&) = delete;

  //! measured <= bound
  bool at_most(const std::string& check, double measured, double bound, const std::string& reason);
  //! measured >= bound
  bool at_least(const std::string& check, double measured, double bound, const std::string& reason);
  //! |measured - expected| <= tol
  bool near(const std::string& check, double measured, double expected, double tol, const std::string& reason);
  //! |measured - expected| <= rel_tol |expected|
  bool near_rel(const std::string& check, double measured, double expected, double rel_tol,
                const std::string& reason);
  //! lo <= measured <= hi
  bool within(const std::string& check, double measured, double lo, double hi, const std::string& reason);
  //! a boolean property; measured is recorded as 1 (true) or 0
  bool holds(const std::string& check, bool ok, const std::string& reason);
  //! a precondition of the comparisons (e.g. "run completed"): recorded like holds(), tallied apart
  bool precondition(const std::string& check, bool ok, const std::string& reason);

  bool add(CheckRecord r);
  const std::vector<CheckRecord>& records() const { return records_; }
  int failures() const;
  const std::string& suite() const { return suite_; }
  //! Writes (appends) the records not yet written; called by the destructor too.
  void flush();

 private:
  std::string suite_;
  std::vector<CheckRecord> records_;
  std::size_t written_ = 0;
};

//! Formats a double for a record (%.6g, or full precision when asked).
std::string fmt(double v, int digits = 6);

//! Reads all *.tsv records under `dir`.
std::vector<CheckRecord> read_records(const std::string& dir);

}  // namespace sph::harness
