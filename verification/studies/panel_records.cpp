//! \file panel_records.cpp
//! \brief Verification study panel_records: a panel-study run recorded (`panel-study --record`, no snapshots)
//! and restored into a fresh folder (`--restore`) collects to the run's own measures and field pictures; a record of
//! other solver code or another configuration is not restored, a folder holding a run of its own is left alone, an
//! interrupted run is not recorded. Runs the real slamsph on a copy of verification/panel_records inside --out.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/study_args.hpp"
#include "run/runner.hpp"

namespace {
namespace fs = std::filesystem;
using sph::harness::shell_quote;

std::string slurp(const fs::path& p) { return sph::run::read_text(p.string()); }
//! The lines of a file that are not comments (the headers name the git sha of the build that wrote them).
std::string data_lines(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out += line + "\n";
  return out;
}
void replace_first(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw sph::InputError(file.string() + " does not contain \"" + from + "\"");
  text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

struct Result {
  int code = -1;
  std::string text;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = sph::harness::parse_study_args(argc, argv, "panel_records");
    const fs::path exe = fs::absolute(fs::path(argv[0])).parent_path() / "slamsph";
    if (!fs::exists(exe)) throw sph::InputError("the slamsph executable is not next to the study: " + exe.string());
    const fs::path src = fs::absolute(fs::path(args.case_dir)), out = fs::absolute(fs::path(args.out));
    const auto bound = sph::harness::read_bound(*args.checks["bounds"].as_table(), "bounds", "record_bytes");
    sph::harness::CheckLog log("panel_records");
    // `slamsph panel-study ARGS`, its output (stdout + stderr) and exit code; the child writes no check records
    int n_cmd = 0;
    auto slamsph = [&](const std::string& a) {
      const fs::path logf = out / ("command" + std::to_string(++n_cmd) + ".log");
      const std::string cmd =
          "env -u SLAMSPH_CHECK_DIR " + shell_quote(exe.string()) + " panel-study " + a + " > " + shell_quote(logf.string()) + " 2>&1";
      const int status = std::system(cmd.c_str());
      Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(logf)};
      std::cout << "panel_records: slamsph panel-study " << a << " -> exit " << r.code << "\n";
      return r;
    };
    // a copy of the study (records go to STUDY/records, inside the output folder)
    auto study_copy = [&](const std::string& name) {
      const fs::path d = out / name;
      fs::remove_all(d);
      fs::create_directories(d);
      fs::copy_file(src / "study.toml", d / "study.toml");
      fs::copy_file(src / "panel.toml", d / "panel.toml");  // follows the link to validation/lng_panel/panel.toml
      return d;
    };
    for (const char* d : {"runs", "restored", "rerecord", "other_solver", "other_config", "own_run"}) fs::remove_all(out / d);
    const fs::path study = study_copy("study"), runs = out / "runs", restored = out / "restored";
    const std::string folder = "U5.5_d4_default";
    const std::string base = " --tier default --threads 1";

    // 1. the run and its collect
    Result r = slamsph(shell_quote(study.string()) + base + " --point U5.5_d4 --out " + shell_quote(runs.string()));
    log.holds("the point runs (exit 0)", r.code == 0, "a 16 mm run of the LNG panel (" + std::to_string(r.code) + ")");
    r = slamsph(shell_quote(study.string()) + base + " --collect --out " + shell_quote(runs.string()));
    log.holds("the run collects (exit 0)", r.code == 0, "the study has no checks: only 'run completed' (" + std::to_string(r.code) + ")");
    const std::string events = data_lines(runs / "events.dat");
    // the last two fields of the point's row: the largest trapped-air area and pressure
    std::istringstream row(events);
    std::vector<std::string> field;
    for (std::string w; row >> w;) field.push_back(w);
    const bool closes = field.size() >= 2 && field[field.size() - 1] != "nan" && field[field.size() - 2] != "nan";
    log.holds("the trapped air closes in the run", closes,
              "events.dat's largest air area and pressure are measured (the right dent reaches the water before the end): the air series is compared "
              "below, so it must hold the values the checks of the real study use (" +
                  events + ")");

    // 2. --record: the small files and the air series, no snapshot
    r = slamsph(shell_quote(study.string()) + base + " --record --out " + shell_quote(runs.string()));
    const fs::path rec = study / "records" / folder;
    log.holds("--record records the completed run", r.code == 0 && r.text.find("1 recorded, 0 already recorded, 0 not") != std::string::npos,
              "one completed run of this configuration and solver code: recorded, exit 0 (" + r.text + ")");
    std::uintmax_t bytes = 0;
    bool no_snapshot = true, complete = true;
    for (const char* f : {"run.json", "config.resolved.toml", "points.csv", "bodies.csv", "probes.csv", "air_region.dat"})
      complete = complete && fs::exists(rec / f);
    if (fs::exists(rec))
      for (const auto& e : fs::directory_iterator(rec)) {
        bytes += fs::file_size(e.path());
        no_snapshot = no_snapshot && e.path().extension() != ".h5";
      }
    log.holds("the record holds run.json, the configuration, points, bodies, probes and air_region.dat", complete,
              "what the collect reads of a run, the snapshots' air series in place of the snapshots (" + rec.string() + ")");
    int pictures = 0;
    for (const char* f : {"field_0.dat", "field_1.dat"}) pictures += fs::exists(rec / f) && !data_lines(rec / f).empty() ? 1 : 0;
    log.holds("the record holds the base point's 2 field pictures", pictures == 2,
              "the study's field_times name 2 instants and this point is its base point: field_0.dat, field_1.dat, the particles near the "
              "panel, so that a restored run still draws them (" + std::to_string(pictures) + " found)");
    log.holds("the record holds no snapshot", no_snapshot, "a record is small enough to commit: no particles_*.h5");
    log.at_most("record size [bytes]", static_cast<double>(bytes), bound.max, bound.why);
    // the same run recorded again: the record is left as it is (a committed record is not rewritten)
    {
      const bool had = fs::exists(rec / "air_region.dat");
      const auto stamp = had ? fs::last_write_time(rec / "air_region.dat") : fs::file_time_type{};
      r = slamsph(shell_quote(study.string()) + base + " --record --out " + shell_quote(runs.string()));
      log.holds("--record again leaves the record of the same run untouched",
                had && r.code == 0 && r.text.find("0 recorded, 1 already recorded, 0 not") != std::string::npos &&
                    fs::last_write_time(rec / "air_region.dat") == stamp,
                "the run's run.json equals the record's, byte for byte: already recorded, air_region.dat not rewritten (" + r.text + ")");
    }

    // 3. --restore into a fresh folder, collect: the same measures as the run's own collect
    r = slamsph(shell_quote(study.string()) + base + " --restore --out " + shell_quote(restored.string()));
    log.holds("--restore restores the record",
              r.code == 0 && r.text.find("1 restored") != std::string::npos && fs::exists(restored / folder / "restored.txt"),
              "a record of this configuration and solver code, into a folder without that run: copied, with restored.txt (" + r.text + ")");
    r = slamsph(shell_quote(study.string()) + base + " --collect --out " + shell_quote(restored.string()));
    log.holds("the restored run collects (exit 0)", r.code == 0,
              "its run.json says completed with this configuration (" + std::to_string(r.code) + ")");
    for (const std::string f : {"peaks.dat", "events.dat", "bubble_U5.5_d4.dat", "series_U5.5_d4.dat", "field_0.dat", "field_1.dat"}) {
      const std::string a = data_lines(runs / f), b = data_lines(restored / f);
      log.holds("restored " + f + " = the run's", !a.empty() && a == b,
                "the collect of a record measures what it measures of the run with its snapshots (the air series written at 17 digits; the field pictures copied from the record): every data "
                "line the same (" +
                    std::to_string(a.size()) + " and " + std::to_string(b.size()) + " characters)");
    }
    // a second --restore: the folder holds the run, nothing is copied and nothing is said against the record
    r = slamsph(shell_quote(study.string()) + base + " --restore --out " + shell_quote(restored.string()));
    log.holds("--restore leaves a folder holding the run alone",
              r.code == 0 && r.text.find("0 restored") != std::string::npos && r.text.find("not used") == std::string::npos,
              "the folder holds the completed run already (" + r.text + ")");

    // a restored run (no snapshots) recorded again: its air_region.dat is the record's, the record the same
    {
      const fs::path s5 = study_copy("rerecord");
      r = slamsph(shell_quote(s5.string()) + base + " --record --out " + shell_quote(restored.string()));
      const fs::path rec2 = s5 / "records" / folder;
      bool same = r.code == 0;
      for (const char* f : {"run.json", "config.resolved.toml", "points.csv", "bodies.csv", "probes.csv", "air_region.dat", "field_0.dat", "field_1.dat"})
        same = same && fs::exists(rec2 / f) && slurp(rec2 / f) == slurp(rec / f);
      log.holds(
          "a restored run records to the same record", same,
          "a folder without snapshots keeps its air_region.dat and field pictures: recording it again gives the record it came from, file for "
          "file (" + r.text + ")");
    }

    // 4. refusals: another solver hash, another configuration, a run of its own in OUT, an interrupted run
    if (!fs::exists(rec / "run.json")) {
      log.holds("the refusals can be tried", false, "they start from the record of step 2, which was not made");
    } else {
      // a copy of the study holding the record of step 2
      auto with_record = [&](const std::string& name) {
        const fs::path d = study_copy(name);
        fs::create_directories(d / "records");
        fs::copy(rec, d / "records" / folder);
        return d;
      };
      auto restore_into_out = [&](const fs::path& d) {
        return slamsph(shell_quote(d.string()) + base + " --restore --out " + shell_quote((d / "out").string()));
      };
      const fs::path s2 = with_record("other_solver");
      replace_first(s2 / "records" / folder / "run.json", "\"solver_hash\": \"", "\"solver_hash\": \"other-");
      r = restore_into_out(s2);
      log.holds("a record of other solver code is not restored",
                r.code == 0 && r.text.find("other solver code") != std::string::npos && r.text.find("0 restored") != std::string::npos &&
                    !fs::exists(s2 / "out" / folder),
                "its run.json names another solver hash: the numerics differ, the point must run again (" + r.text + ")");

      const fs::path s3 = with_record("other_config");
      replace_first(s3 / "study.toml", "after_contact_fall = 0.03", "after_contact_fall = 0.031");
      r = restore_into_out(s3);
      log.holds("a record of another configuration is not restored",
                r.code == 0 && r.text.find("another configuration") != std::string::npos && !fs::exists(s3 / "out" / folder),
                "the study file changed (a longer run): the record's configuration hash differs (" + r.text + ")");

      const fs::path s4 = with_record("own_run");
      fs::create_directories(s4 / "out" / folder);
      fs::copy_file(rec / "run.json", s4 / "out" / folder / "run.json");
      replace_first(s4 / "out" / folder / "run.json", "\"status\": \"completed\"", "\"status\": \"interrupted\"");
      r = restore_into_out(s4);
      log.holds("a folder holding an interrupted run is left alone",
                r.code == 0 && r.text.find("holds a run of its own") != std::string::npos && !fs::exists(s4 / "out" / folder / "restored.txt"),
                "a run being continued from its checkpoint is not overwritten by a record (" + r.text + ")");
      fs::remove_all(s4 / "records");
      r = slamsph(shell_quote(s4.string()) + base + " --record --out " + shell_quote((s4 / "out").string()));
      log.holds("an interrupted run is not recorded",
                r.code == 1 && r.text.find("not recorded: not completed") != std::string::npos && !fs::exists(s4 / "records" / folder),
                "only a completed run is a record; exit 1 (" + std::to_string(r.code) + ": " + r.text + ")");
    }
    std::cout << "panel_records: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "panel_records: " << e.what() << "\n";
    return 2;
  }
}
