//! \file failures.cpp
//! \brief Verification study failures: bad input and failing runs through the real command
//! line. Each checks.toml [[scenario]] runs `slamsph ARGS [--out DIR]` from the repository root with
//! std::system, and must exit with the stated code and print the stated strings. For failed runs
//! (exit 3): run.json says "failed" with the message, the last snapshot is complete (every dataset
//! readable) and probes.csv / diagnostics.csv hold only whole rows.
#include <hdf5.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/study_args.hpp"
#include "io/table_reader.hpp"

namespace {
namespace fs = std::filesystem;
using sph::harness::shell_quote;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
//! The newest particles_*.h5 opens and its fluid datasets read in full.
bool snapshot_complete(const fs::path& dir, std::string& which) {
  fs::path best;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("particles_", 0) == 0 && e.path().extension() == ".h5" && (best.empty() || n > best.filename().string())) best = e.path();
  }
  which = best.filename().string();
  if (best.empty()) return false;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(best.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  bool ok = true;
  for (const char* name : {"fluid/position", "fluid/velocity", "fluid/density", "fluid/pressure", "fluid/id"}) {
    const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
    if (set < 0) {
      ok = false;
      continue;
    }
    const hid_t sp = H5Dget_space(set);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
    ok = ok && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0;
    H5Sclose(sp);
    H5Dclose(set);
  }
  H5Fclose(f);
  return ok;
}
//! Every data row of a CSV has as many fields as its column-name line.
bool whole_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  long cols = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const long n = 1 + static_cast<long>(std::count(line.begin(), line.end(), ','));
    if (cols < 0) cols = n;
    else if (n != cols) return false;
  }
  return cols > 0;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = sph::harness::parse_study_args(argc, argv, "failures");
    const fs::path exe = fs::absolute(fs::path(argv[0])).parent_path() / "slamsph";
    const fs::path root = fs::absolute(fs::path(args.case_dir)).parent_path().parent_path();  // verification/failures -> repo
    if (!fs::exists(exe)) throw sph::InputError("the slamsph executable is not next to the study: " + exe.string());
    sph::io::TableReader top(args.checks, "");
    sph::harness::CheckLog log("failures");
    int k = 0;
    std::set<std::string> started;
    for (const toml::table* t : top.tables("scenario")) {
      sph::io::TableReader r(*t, "scenario[" + std::to_string(k++) + "]");
      const std::string name = r.string("name", std::nullopt), why = r.string("why", std::nullopt);
      const auto a = r.strings("args", {}, {}), expect = r.strings("expect", {}, {});
      const bool with_out = r.boolean("out", false);
      const long want = r.integer("exit", std::nullopt, 0, 255);
      // scenarios with the same `folder` share their output folder (the first one starts it empty): a run
      // interrupted by one scenario is continued by the next
      const std::string folder = r.string("folder", "scenario" + std::to_string(k));
      // a repository script (e.g. scripts/validate) instead of slamsph, with environment settings NAME=VALUE
      const std::string script = r.string("script", "");
      const auto env = r.strings("env", {}, {});
      // before the command: in the scenario folder's FILE, the first FROM becomes TO (e.g. another solver hash)
      const auto rewrite = r.strings("rewrite", {}, {});
      r.finish();
      if (!rewrite.empty() && rewrite.size() != 3)
        throw sph::InputError("scenario \"" + name + "\": rewrite must be [FILE, FROM, TO]");
      const fs::path dir = fs::absolute(fs::path(args.out)) / folder;
      if (!started.count(folder)) fs::remove_all(dir);
      started.insert(folder);
      fs::create_directories(dir);
      if (!rewrite.empty()) {
        const fs::path file = dir / rewrite[0];
        std::string text = slurp(file);
        const std::size_t at = text.find(rewrite[1]);
        if (at == std::string::npos)
          throw sph::InputError("scenario \"" + name + "\": " + file.string() + " does not contain \"" + rewrite[1] + "\"");
        text.replace(at, rewrite[1].size(), rewrite[2]);
        std::ofstream(file) << text;
      }
      std::string cmd = "cd " + shell_quote(root.string()) + " && env";
      for (const auto& e : env) cmd += " " + shell_quote(e);
      cmd += " " + shell_quote(script.empty() ? exe.string() : script);
      for (const auto& s : a) cmd += " " + shell_quote(s);
      if (with_out) cmd += " --out " + shell_quote((dir / "run").string());
      if (script.empty()) cmd += " --threads 2";
      cmd += " > " + shell_quote((dir / "output.log").string()) + " 2>&1";
      const int status = std::system(cmd.c_str());
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      const std::string text = slurp(dir / "output.log");
      const std::string tag = name + ": ";
      log.holds(tag + "exit code " + std::to_string(want), code == want,
                why + " (got exit " + std::to_string(code) + "; output in " + (dir / "output.log").string() + ")");
      std::string missing;
      for (const auto& e : expect)
        if (text.find(e) == std::string::npos) missing += (missing.empty() ? "" : ", ") + ("\"" + e + "\"");
      log.holds(tag + (want == 0 ? "output has the expected lines" : "message names what, where and when"), missing.empty(),
                "the message must contain each of the expected strings" + (missing.empty() ? std::string() : "; missing " + missing));
      if (want == 3) {
        const std::string rj = slurp(dir / "run" / "run.json");
        log.holds(tag + "run.json status failed", rj.find("\"status\": \"failed\"") != std::string::npos,
                  "the manifest records the failure and its message");
        std::string which;
        log.holds(tag + "last snapshot complete", snapshot_complete(dir / "run", which),
                  "a last snapshot of the offending state, every dataset readable (" + which + ")");
        log.holds(tag + "diagnostics.csv whole rows", whole_rows(dir / "run" / "diagnostics.csv"),
                  "everything written before the failure stays valid (no truncated row)");
        if (fs::exists(dir / "run" / "probes.csv"))
          log.holds(tag + "probes.csv whole rows", whole_rows(dir / "run" / "probes.csv"), "outputs written before the failure stay valid");
      }
    }
    top.finish();
    std::cout << "failures: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "failures: " << e.what() << "\n";
    return 2;
  }
}
