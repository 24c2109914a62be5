//! \file restart.cpp
//! \brief Verification study restart: an interrupted run (checkpoint after N steps) continued with
//! --restart must equal the uninterrupted run bit for bit: final snapshots compared byte by byte (fluid and
//! wall arrays), and every output file (text byte for byte, snapshots array by array). Runs through run::run_case.
//! Cases: checks.toml (one interrupted at a step that is neither a probe sample nor a snapshot step).
#include <hdf5.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/study_args.hpp"
#include "io/table_reader.hpp"
#include "run/runner.hpp"

namespace {
namespace fs = std::filesystem;

std::vector<double> dataset(const std::string& file, const char* name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw sph::RunError("cannot open " + file);
  const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(f);
  return v;
}

std::string last_snapshot(const fs::path& dir) {
  std::string best;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("particles_", 0) == 0 && e.path().extension() == ".h5" && n > best) best = n;
  }
  return (dir / best).string();
}
//! The outputs of the continuous run `a` that the restarted run `b` lacks or writes otherwise: every text file
//! byte for byte, every snapshot particles_*.h5 array by array (HDF5 files carry their own object times), except
//! run.json (wall times, segment steps), the checkpoints and the files planted before the run.
std::vector<std::string> differing_outputs(const fs::path& a, const fs::path& b) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string n = e.path().filename().string();
    if (n == "run.json" || n == "notes.txt" || n.rfind("checkpoint_", 0) == 0) continue;
    if (!fs::exists(b / n)) {
      out.push_back(n + " (missing)");
    } else if (e.path().extension() == ".h5") {
      for (const char* set : {"fluid/position", "fluid/velocity", "fluid/density", "fluid/pressure", "fluid/id", "walls/position"}) {
        const auto va = dataset(e.path().string(), set), vb = dataset((b / n).string(), set);
        if (va.size() != vb.size() || (!va.empty() && std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) != 0)) {
          out.push_back(n + ":" + set);
          break;
        }
      }
    } else if (sph::run::read_text(e.path().string()) != sph::run::read_text((b / n).string())) {
      out.push_back(n);
    }
  }
  for (const auto& e : fs::directory_iterator(b)) {
    const std::string n = e.path().filename().string();
    if (!fs::exists(a / n) && n.rfind("checkpoint_", 0) != 0) out.push_back(n + " (extra)");
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const sph::harness::StudyArgs args = sph::harness::parse_study_args(argc, argv, "restart");
    const std::string why = args.checks["bounds"]["why"].value<std::string>().value_or("");
    sph::harness::CheckLog log("restart");
    int k = 0;
    for (const toml::table* run : sph::io::TableReader(args.checks, "").tables("run")) {
      const std::string case_file = (fs::path(args.case_dir) / run->get_as<std::string>("case")->get()).string();
      std::vector<std::string> sets;
      for (const auto& e : *run->get_as<toml::array>("set")) sets.push_back(e.value<std::string>().value());
      const long stop = (*run)["stop_after_steps"].value<long>().value();
      const auto spec = sph::run::load_case(case_file, sets);
      const std::string id = run->get_as<std::string>("name") ? run->get_as<std::string>("name")->get() : spec.id;  // checks' label
      const fs::path a = fs::path(args.out) / ("run" + std::to_string(k) + "_continuous");
      const fs::path b = fs::path(args.out) / ("run" + std::to_string(k) + "_restarted");
      fs::remove_all(a);
      fs::remove_all(b);
      // a used folder: an earlier run's snapshot and checkpoint, and a file of the user's (particles.xdmf is not planted:
      // the snapshot writer rewrites it from its own entries, so a check on it could not fail)
      fs::create_directories(a);
      for (const char* f : {"particles_999999.h5", "checkpoint_999999.h5", "notes.txt"}) std::ofstream(a / f) << "earlier\n";
      sph::run::RunOptions opt;
      opt.quiet = true;
      opt.out_dir = a.string();
      sph::run::run_case(spec, opt);
      log.holds(id + ": a fresh run into a used folder removed the earlier run's snapshots and checkpoints, kept the rest",
                !fs::exists(a / "particles_999999.h5") && !fs::exists(a / "checkpoint_999999.h5") && fs::exists(a / "notes.txt"),
                "the collect reads every particles_*.h5 of a run folder as that run's (bubble areas, fields): an earlier run's "
                "would be mixed in; files that are not the solver's are the user's");
      opt.out_dir = b.string();
      opt.stop_after_steps = stop;
      const auto first = sph::run::run_case(spec, opt);
      log.holds(id + ": the first part stopped with a checkpoint", first.status == "interrupted" && fs::exists(first.checkpoint),
                "the stop after N steps must write checkpoint_NNNNNN.h5 (as SIGINT and --wall-time do)");
      opt.stop_after_steps = 0;
      opt.restart = first.checkpoint;
      const auto second = sph::run::run_case(spec, opt);
      {  // run.json of the continued run: steps in all, and the steps of this process (its rate counts those only)
        const std::string j = sph::run::read_text((b / "run.json").string());
        auto field = [&](const std::string& key) {
          const std::size_t at = j.find("\"" + key + "\": ");
          return at == std::string::npos ? -1L : std::atol(j.c_str() + at + key.size() + 4);
        };
        log.holds(id + ": run.json of the continued run: steps = all steps, segment_steps = steps after the checkpoint",
                  field("steps") == second.steps && field("segment_steps") == second.steps - stop,
                  "a continued run's particle-steps per second is its own steps over its own wall time (the steps before the "
                  "checkpoint were timed by another process)");
      }
      const std::string fa = last_snapshot(a), fb = last_snapshot(b);
      long differing = 0;
      for (const char* set : {"fluid/position", "fluid/velocity", "fluid/density", "fluid/pressure", "fluid/id", "walls/position", "walls/velocity"}) {
        const auto va = dataset(fa, set), vb = dataset(fb, set);
        if (va.size() != vb.size()) { differing += static_cast<long>(std::max(va.size(), vb.size())); continue; }
        for (std::size_t i = 0; i < va.size(); ++i) differing += std::memcmp(&va[i], &vb[i], sizeof(double)) != 0;
      }
      log.at_most(id + ": values differing in the final snapshot (restarted vs continuous)", static_cast<double>(differing), 0.0, why);
      log.holds(id + ": same final snapshot name (same step count)", fs::path(fa).filename() == fs::path(fb).filename(), why);
      const std::string pa = sph::run::read_text((a / "probes.csv").string()), pb = sph::run::read_text((b / "probes.csv").string());
      if (!pa.empty() || !pb.empty()) log.holds(id + ": probes.csv identical", pa == pb, why + "; probe rows appended after the restart");
      const std::vector<std::string> differ = differing_outputs(a, b);
      std::string names;
      for (const auto& n : differ) names += (names.empty() ? "" : ", ") + n;
      log.holds(id + ": every output file identical (text byte for byte, snapshots array by array)" + (names.empty() ? "" : ": differ " + names),
                differ.empty(), why + "; the output schedule (next probe sample, next snapshot) is part of the checkpoint, so the outputs "
                "after an interruption at any step fall on the steps of the uninterrupted run");
      ++k;
    }
    std::cout << "restart: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "restart: " << e.what() << "\n";
    return 2;
  }
}
