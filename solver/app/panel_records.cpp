//! \file panel_records.cpp
//! \brief `slamsph panel-study DIR ... --record | --restore`: the records of a panel study's long runs (hours each; their
//! run folders, gigabytes of snapshots, live in the build tree). --record keeps what the collect reads of a completed
//! run (kRecordFiles, the trapped-air series air_region.dat, the base point's field pictures) in DIR/records/<run
//! folder>/; --restore copies it back where OUT has no run of that folder. Both only for the run's configuration hash
//! and this build's solver hash: a record of other numerics is refused by name, and that point runs again.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/panel_study.hpp"
#include "core/error.hpp"
#include "io/table_reader.hpp"
#include "run/case_spec.hpp"
#include "run/runner.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;

//! The files a record keeps (besides air_region.dat): what the collect reads of a run.
constexpr const char* kRecordFiles[] = {"run.json", "config.resolved.toml", "points.csv", "bodies.csv", "probes.csv"};
//! Written into a restored folder: where it came from.
constexpr const char* kRestoredNote = "restored.txt";

bool has(const std::string& json, const std::string& key, const std::string& value) {
  return json.find("\"" + key + "\": " + value) != std::string::npos;
}

//! Why the run in `dir` (a run folder or a record) cannot be recorded or restored for this configuration and this
//! build's solver code; "" when it can.
std::string unusable(const fs::path& dir, const std::string& config_hash) {
  const std::string j = run::read_text((dir / "run.json").string());
  if (j.empty()) return "no run.json";
  if (run::cached_run_status(dir.string(), config_hash) != "completed")
    return has(j, "config_hash", "\"" + config_hash + "\"") ? "not completed" : "another configuration (the case or study file changed)";
  if (!has(j, "solver_hash", "\"" + std::string(kSolverHash) + "\""))
    return "other solver code (this build's solver hash is " + std::string(kSolverHash) + ")";
  return "";
}

//! One run folder the command acts on: its study (the tier's, or a rung's), point, folder in OUT, record folder and
//! configuration hash.
struct Folder {
  PanelStudy study;
  PanelPoint point;
  fs::path dir, rec;
  std::string hash;
};

//! Every run folder the command acts on: the tier's points, or the ladder's rungs.
std::vector<Folder> folders(const PanelStudy& s, const std::string& out, bool ladder) {
  std::vector<std::pair<PanelStudy, PanelPoint>> pts;
  if (ladder)
    for (double d : s.ladder.dx) {
      PanelStudy r = rung_study(s, d);
      const PanelPoint p = r.points.front();
      pts.emplace_back(std::move(r), p);
    }
  else
    for (const auto& p : s.points) pts.emplace_back(s, p);
  std::vector<Folder> res;
  for (auto& [st, p] : pts) {
    const fs::path dir = st.run_dir(out, p);
    const std::string hash = io::fnv1a_hex(run::resolved_text(run::load_case(st.case_file, st.overrides(p))));
    res.push_back({st, p, dir, fs::path(s.dir) / "records" / dir.filename(), hash});
  }
  return res;
}

void copy_over(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw InputError("panel-study: cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
}

}  // namespace

int record_panel_runs(const PanelStudy& s, const std::string& out, bool ladder) {
  int recorded = 0, already = 0, refused = 0;
  for (const Folder& f : folders(s, out, ladder)) {
    const fs::path &dir = f.dir, &rec = f.rec;
    if (!fs::exists(dir / "run.json")) continue;  // not run here (at most a used.stamp): nothing to say
    const std::string why = unusable(dir, f.hash);
    if (!why.empty()) {
      std::cout << "panel-study --record: " << dir.string() << " not recorded: " << why << "\n";
      ++refused;
      continue;
    }
    // the same run (its run.json, with its wall time, byte for byte) recorded before: left as it is, so that a
    // second --record does not rewrite a committed record (its air series' header names the recording build)
    const bool pictures = !ladder && f.point.name == s.base_point;  // the collect draws the base point's fields only
    if (fs::exists(rec / "run.json") && run::read_text((rec / "run.json").string()) == run::read_text((dir / "run.json").string())) {
      std::cout << "panel-study --record: " << dir.string() << " already recorded in " << rec.string();
      if (pictures && !fs::exists(rec / panel_field_file(0)))  // a record without its field pictures: added from the run
        std::cout << " (its field pictures added: " << write_panel_fields(f.study, f.point, dir, rec) << " files)";
      std::cout << "\n";
      ++already;
      continue;
    }
    fs::create_directories(rec);
    for (const char* name : kRecordFiles) copy_over(dir / name, rec / name);
    if (validate::snapshot_files(dir.string()).empty()) {  // itself restored: its air_region.dat is the record's
      if (!fs::exists(dir / kAirRegionFile))
        throw InputError("panel-study --record: " + dir.string() + " has neither snapshots nor " + kAirRegionFile);
      copy_over(dir / kAirRegionFile, rec / kAirRegionFile);
    } else {
      write_air_region(f.study, f.point, dir, rec / kAirRegionFile);
    }
    if (pictures) write_panel_fields(f.study, f.point, dir, rec);
    std::cout << "panel-study --record: " << dir.string() << " -> " << rec.string() << "\n";
    ++recorded;
  }
  std::cout << "panel-study --record: " << recorded << " recorded, " << already << " already recorded, " << refused << " not" << std::endl;
  return refused > 0 ? 1 : 0;
}

int restore_panel_runs(const PanelStudy& s, const std::string& out, bool ladder) {
  int restored = 0;
  for (const Folder& f : folders(s, out, ladder)) {
    const fs::path &dir = f.dir, &rec = f.rec;
    if (!fs::exists(rec / "run.json")) continue;
    const std::string why = unusable(rec, f.hash);
    if (!why.empty()) {
      std::cout << "panel-study --restore: the record " << rec.string() << " is not used: " << why << " (the run is made again)\n";
      continue;
    }
    bool own = false;  // OUT holds a run of this folder (completed, interrupted with a checkpoint, failed): left alone
    if (fs::exists(dir))
      for (const auto& e : fs::directory_iterator(dir)) own = own || e.path().filename() != "used.stamp";
    if (own) {
      if (run::cached_run_status(dir.string(), f.hash) != "completed")
        std::cout << "panel-study --restore: the record " << rec.string() << " is not used: " << dir.string()
                  << " holds a run of its own (remove that folder to use the record)\n";
      continue;
    }
    fs::create_directories(dir);
    for (const char* name : kRecordFiles) copy_over(rec / name, dir / name);
    copy_over(rec / kAirRegionFile, dir / kAirRegionFile);
    write_panel_fields(f.study, f.point, rec, dir);  // the base point's field pictures, when the record kept them
    std::ofstream(dir / kRestoredNote) << "restored from " << rec.string() << " by slamsph panel-study --restore (git " << kGitSha
                                       << "): a record of a completed run without its snapshots\n";
    std::cout << "panel-study --restore: " << rec.string() << " -> " << dir.string() << "\n";
    ++restored;
  }
  std::cout << "panel-study --restore: " << restored << " restored" << std::endl;
  return 0;
}

}  // namespace sph::app
