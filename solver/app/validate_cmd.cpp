//! \file validate_cmd.cpp
//! \brief `slamsph validate-case DIR [--tier default|paper] --out OUT [--threads N] [--quiet]`: runs DIR/case.toml
//! through run::run_case at the tier's overrides (DIR/checks.toml [tiers.<tier>] set), reusing OUT/run when its
//! run.json is "completed" with the same config_hash; scales the curves (T = t sqrt(f g / L), P = p / (rho0 g L),
//! Z = x / L), writes sim_/exp_<series>.dat, evaluates the [[check]] metrics (validate_data.hpp) into check records
//! (suite = case id) and runs the [[compare]] variants (validate_compare.hpp).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/commands.hpp"
#include "app/setup_check.hpp"
#include "app/study_cli.hpp"
#include "app/validate_compare.hpp"
#include "app/validate_data.hpp"
#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/latex.hpp"
#include "io/table_reader.hpp"
#include "run/runner.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;
using validate::Curve;

std::string slurp(const fs::path& p) { return run::read_text(p.string()); }

std::string json_field(const std::string& json, const std::string& key) {
  const auto k = json.find("\"" + key + "\": ");
  if (k == std::string::npos) return "?";
  auto b = k + key.size() + 4;
  if (json[b] != '"') return json.substr(b, json.find_first_of(",\n}", b) - b);
  std::string out;  // a JSON string: up to the closing unescaped quote
  for (auto i = b + 1; i < json.size() && json[i] != '"'; ++i) out += json[i] == '\\' && i + 1 < json.size() ? json[++i] : json[i];
  return out;
}

struct Series {
  std::string name, kind, source, data;  //!< kind: "probe" (source = probe name) | "front" (source = phase)
  std::vector<std::string> overlays;     //!< further data files drawn, not checked
  Curve sim, ref;                        //!< scaled
};

void write_dat(const fs::path& path, const Curve& c, const std::string& title, const std::vector<std::string>& header,
               const std::string& columns) {
  std::ofstream o(path);
  o.precision(9);
  o << "# " << title << "\n# slamsph git " << kGitSha << "\n";
  for (const auto& h : header) o << "# | " << (h.size() > 1 ? h.substr(1) : std::string()) << "\n";
  o << "# " << columns << "\n";
  for (std::size_t k = 0; k < c.x.size(); ++k) o << c.x[k] << " " << c.y[k] << "\n";
}

std::string num(double v) { return harness::fmt(v, 4); }

//! An array of strings at `key` of table `t` (absent: empty); InputError naming `where` otherwise.
std::vector<std::string> strings(const toml::table& t, const std::string& key, const std::string& where) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  if (n == nullptr) return out;
  const toml::array* a = n->as_array();
  if (a == nullptr) throw InputError(where + "." + key + " must be an array of strings");
  for (const auto& e : *a) {
    const auto v = e.value<std::string>();
    if (!v) throw InputError(where + "." + key + " must be an array of strings");
    out.push_back(*v);
  }
  return out;
}
//! Rejects keys of `t` outside `allowed` (typos), as TableReader::finish does.
void only_keys(const toml::table& t, const std::string& where, const std::vector<std::string>& allowed) {
  for (const auto& [k, v] : t) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || std::string(k.str()) == a;
    if (!ok) throw InputError(where + "." + std::string(k.str()) + " is not a known key");
  }
}
}  // namespace

int run_validate_case(const Args& args) {
  const StudyCli cli = parse_study_cli(args, "validate-case", {}, {"--setup-only"});
  if (cli.help) {
    std::cout << "usage: slamsph validate-case DIR [--tier default|paper] --out OUT [--threads N] [--wall-time S] [--quiet]\n"
                 "  runs DIR/case.toml at the tier of DIR/checks.toml into OUT/run (cached by configuration hash),\n"
                 "  writes OUT/sim_*.dat, exp_*.dat, metrics.tex, run_info.tex and check records ($SLAMSPH_CHECK_DIR)\n"
                 "  --setup-only: build the initial state of the case and of each [[compare]] variant at this tier, take no\n"
                 "  step, write nothing (--out not needed): exit 0 when all would start, 2 with the set-up error otherwise\n";
    return 0;
  }
  const bool setup_only = cli.flags.count("--setup-only") > 0;
  if (cli.out.empty() && !setup_only) throw InputError("usage: slamsph validate-case DIR --out OUT (see --help)");
  const std::string &dir = cli.dir, &out = cli.out, &tier = cli.tier;
  run::RunOptions opt = cli.run_options("");
  opt.quiet = cli.quiet;

  // ---- checks.toml: tier overrides, scaling, series, checks ----
  const fs::path checks_path = fs::path(dir) / "checks.toml";
  toml::table checks;
  try {
    checks = toml::parse_file(checks_path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(checks_path.string() + ": " + std::string(e.description()));
  }
  io::TableReader top(checks, "");
  std::vector<std::string> overrides;
  std::string tier_why;
  {
    io::TableReader tiers(*top.table("tiers", true), "tiers");
    for (const char* t : {"default", "paper"}) {
      const toml::table& tt = *tiers.table(t, true);
      const std::string where = std::string("tiers.") + t;
      only_keys(tt, where, {"set", "why"});
      io::TableReader tr(tt, where);
      const std::string why = tr.string("why", std::nullopt);
      const std::vector<std::string> sets = strings(tt, "set", where);
      if (tier == t) {
        overrides = sets;
        tier_why = why;
      }
    }
    tiers.finish();
  }
  double L = 0, f_g = 0;
  std::string scaling_why;
  {
    io::TableReader s(*top.table("scaling", true), "scaling");
    L = s.real("length", std::nullopt, 0.0, 1e4, true);
    f_g = s.real("time_gravity_factor", std::nullopt, 0.0, 100.0, true);
    scaling_why = s.string("why", std::nullopt);
    s.finish();
  }
  const run::CaseSpec spec = run::load_case((fs::path(dir) / "case.toml").string(), overrides);
  for (const toml::table* st : top.tables("series")) {  // unreadable data files stop before the run (exit 2)
    std::vector<std::string> files = strings(*st, "overlays", "series");
    if (auto d = (*st)["data"].value<std::string>()) files.push_back(*d);
    for (const auto& f : files)
      if (!std::ifstream(f)) throw InputError("series \"" + (*st)["name"].value_or(std::string("?")) + "\": data file " + f +
                                              " cannot be read (paths are relative to the repository root, where make validate runs)");
  }
  if (setup_only) {
    const std::string where = "validate-case " + dir + " --tier " + tier;
    const std::string built = check_setup(spec);
    std::cout << where << ": the case sets up (" << built << ")" << std::endl;
    for (const toml::table* ct : top.tables("compare")) {
      std::vector<std::string> ov = overrides;
      for (const auto& o : strings(*ct, "set", "compare")) ov.push_back(o);
      const std::string variant = check_setup(run::load_case((fs::path(dir) / "case.toml").string(), ov));
      std::cout << where << ": compare \"" << (*ct)["name"].value_or(std::string("?")) << "\" sets up (" << variant << ")" << std::endl;
    }
    return 0;
  }
  harness::CheckLog log(spec.id);
  if (const char* cd = std::getenv("SLAMSPH_CHECK_DIR")) fs::remove(fs::path(cd) / (spec.id + ".tsv"));  // fresh records

  // ---- the run, cached ----
  fs::create_directories(out);
  const fs::path run_dir = fs::path(out) / "run";
  const validate::CachedRun main_run = validate::run_cached(spec, run_dir, opt);
  const std::string& hash = main_run.hash;
  const bool reused = main_run.reused;
  const bool ran_ok = main_run.ok;
  const std::string run_message = reused && !ran_ok ? json_field(slurp(run_dir / "run.json"), "message") : main_run.message;
  // a failed run still has its probes and snapshots up to the failure: the metrics are evaluated on
  // them, and a window the run did not reach fails (below)
  log.precondition("run completed", ran_ok, ran_ok ? "the case ran to t_end (" + std::string(reused ? "cached run" : "fresh run") + ")"
                                            : "the run failed before t_end: " + run_message);

  // ---- scaled curves ----
  const double g = std::sqrt([&] { double s = 0; for (double c : spec.gravity) s += c * c; return s; }());
  const double t_scale = std::sqrt(f_g * g / L);  // T = t * t_scale
  const double p_scale = spec.phases[0].rho0 * g * L;  // P = p / p_scale
  std::map<std::string, Series> series;
  for (const toml::table* st : top.tables("series")) {
    only_keys(*st, "series", {"name", "kind", "probe", "phase", "data", "overlays"});
    io::TableReader r(*st, "series");
    Series s;
    s.name = r.string("name", std::nullopt);
    s.kind = r.choice("kind", std::nullopt, {"probe", "front"});
    s.source = r.string(s.kind == "probe" ? "probe" : "phase", std::nullopt);
    s.data = r.string("data", std::nullopt);
    s.overlays = strings(*st, "overlays", "series");
    Curve raw = s.kind == "probe" ? validate::read_probe((run_dir / "probes.csv").string(), s.source)
                                  : validate::front_from_snapshots(run_dir.string(), spec.phase_index(s.source, "series.phase"),
                                                                   spec.run.dx);
    s.sim = raw;
    const double y_scale = s.kind == "probe" ? p_scale : L;
    for (std::size_t k = 0; k < raw.x.size(); ++k) {
      s.sim.x[k] = raw.x[k] * t_scale;
      s.sim.y[k] = raw.y[k] / y_scale;
    }
    s.ref = validate::read_csv(s.data);
    const std::string what = s.kind == "probe" ? "pressure at probe " + s.source : "surge front of phase " + s.source;
    std::ostringstream cols;
    cols << "T[-] (= t sqrt(" << f_g << " g / " << L << " m)) " << (s.kind == "probe" ? "P[-] (= p / (rho0 g L), rho0 g L = " : "Z[-] (= x / L, L = ")
         << (s.kind == "probe" ? p_scale : L) << (s.kind == "probe" ? " Pa)" : " m)");
    write_dat(fs::path(out) / ("sim_" + s.name + ".dat"), s.sim,
              "case " + spec.id + ", simulation, " + what + ", tier " + tier + ", dx = " + num(spec.run.dx) + " m, config_hash " + hash,
              raw.header, cols.str() + (s.kind == "probe" ? "; nan = no data" : "; front = max x of the phase + dx/2"));
    write_dat(fs::path(out) / ("exp_" + s.name + ".dat"), s.ref, "case " + spec.id + ", experiment, from " + s.data,
              s.ref.header, s.ref.x_name + " " + s.ref.y_name);
    for (std::size_t k = 0; k < s.overlays.size(); ++k) {
      const Curve o = validate::read_csv(s.overlays[k]);
      write_dat(fs::path(out) / ("exp_" + s.name + "_overlay" + std::to_string(k) + ".dat"), o,
                "case " + spec.id + ", experiment (overlay, not checked), from " + s.overlays[k], o.header, o.x_name + " " + o.y_name);
    }
    series[s.name] = std::move(s);
  }

  // ---- [[compare]]: what a numerical option changes (measured, not checked) ----
  {
    std::map<std::string, validate::ScaledProbe> probes;
    for (const auto& [n, s] : series)
      if (s.kind == "probe") probes[n] = validate::ScaledProbe{s.source, s.sim};
    validate::compare_variants(top.tables("compare"), (fs::path(dir) / "case.toml").string(), overrides, probes, t_scale, p_scale,
                               out, opt);
  }

  // ---- metrics and checks ----
  std::ofstream tex(fs::path(out) / "metrics.tex");
  tex << "\\begin{tabular}{llrrrl}\\toprule\nmetric & window $T$ & simulation & experiment & difference & verdict\\\\\\midrule\n";
  std::ofstream dat(fs::path(out) / "metrics.dat");
  dat << "# case " << spec.id << ", tier " << tier << ", dx = " << spec.run.dx << " m, git " << kGitSha
      << "\n# metric series T0 T1 simulation experiment tolerance verdict (nondimensional, see sim_*.dat)\n";
  for (const toml::table* ct : top.tables("check")) {
    io::TableReader r(*ct, "check");
    const std::string name = r.string("name", std::nullopt);
    const std::string metric = r.choice("metric", std::nullopt, {"peak", "time_of_peak", "impulse", "rms_diff"});
    const std::string sname = r.string("series", std::nullopt);
    const std::vector<double> w = r.reals("window", std::nullopt, 2, -1e9, 1e9);
    const double rel_tol = r.real("rel_tol", -1.0, -1.0, 1e9), abs_tol = r.real("abs_tol", -1.0, -1.0, 1e9);
    const double max = r.real("max", -1.0, -1.0, 1e9);
    const double smooth = r.real("average", 0.0, 0.0, 1e9);  // box average of the simulation over this width of T
    const std::string why = r.string("why", std::nullopt);
    r.finish();
    if (!series.count(sname)) throw InputError("check " + name + ": series \"" + sname + "\" is not defined");
    const Series& s0 = series.at(sname);
    Series s = s0;
    const double reached = s0.sim.x.empty() ? -1e300 : s0.sim.x.back();
    if (!ran_ok && reached < w[1]) {  // the failed run did not reach the window's end: no verdict but FAIL
      log.holds(name, false, why + " [NOT EVALUATED: the run failed at T = " + num(reached) + ", before the window end " + num(w[1]) + "]");
      tex << harness::latex_escape(name) << " & [" << num(w[0]) << ", " << num(w[1]) << "] & \\multicolumn{3}{l}{run ended at $T = "
          << num(reached) << "$} & \\textcolor{red}{FAIL}\\\\\n";
      dat << name << " " << sname << " " << w[0] << " " << w[1] << " nan nan - FAIL(run ended at T=" << reached << ")\n";
      continue;
    }
    if (smooth > 0.0) {
      s.sim = validate::box_average(s0.sim, smooth);
      write_dat(fs::path(out) / ("sim_" + sname + "_average.dat"), s.sim,
                "case " + spec.id + ", simulation " + sname + " box-averaged over dT = " + num(smooth) + " (check " + name + ")",
                {}, "T[-] value[-] (scaled as sim_" + sname + ".dat)");
    }
    const validate::Window win{w[0], w[1]};
    double sim = 0, ref = 0;
    bool ok = false;
    if (metric == "rms_diff") {
      int used = 0;
      sim = validate::rms_diff(s.sim, s.ref, win, used);
      ref = used;
      if (max < 0) throw InputError("check " + name + ": rms_diff needs max");
      ok = log.at_most(name, std::isnan(sim) ? 1e300 : sim, max, why + " [" + std::to_string(used) + " experimental points]");
    } else {
      double sx = 0, rx = 0;
      if (metric == "impulse") {
        sim = validate::impulse(s.sim, win);
        ref = validate::impulse(s.ref, win);
      } else {
        validate::peak(s.sim, win, sim, sx);
        validate::peak(s.ref, win, ref, rx);
        if (metric == "time_of_peak") {
          sim = sx;
          ref = rx;
        }
      }
      if (std::isnan(sim)) sim = 1e300;  // no data in the window: a failure, never a pass
      if (rel_tol >= 0) ok = log.near_rel(name, sim, ref, rel_tol, why);
      else if (abs_tol >= 0) ok = log.near(name, sim, ref, abs_tol, why);
      else throw InputError("check " + name + ": " + metric + " needs rel_tol or abs_tol");
    }
    const std::string tol = metric == "rms_diff" ? "$\\le$ " + num(max) : rel_tol >= 0 ? "rel " + num(rel_tol) : "abs " + num(abs_tol);
    tex << harness::latex_escape(name) << " & [" << num(w[0]) << ", " << num(w[1]) << "] & " << num(sim) << " & "
        << (metric == "rms_diff" ? "(" + num(ref) + " pts)" : num(ref)) << " & "
        << (metric == "rms_diff" ? "--" : num(sim - ref)) << " & " << (ok ? "\\textcolor{passgreen}{PASS}" : "\\textcolor{red}{FAIL}")
        << " (" << tol << ")\\\\\n";
    dat << name << " " << sname << " " << w[0] << " " << w[1] << " " << sim << " " << ref << " " << tol << " " << (ok ? "PASS" : "FAIL") << "\n";
  }
  tex << "\\bottomrule\\end{tabular}\n";
  top.finish();
  const std::string rj = slurp(run_dir / "run.json");
  std::ofstream info(fs::path(out) / "run_info.tex");
  info << "Tier \\texttt{" << tier << "} (" << harness::latex_escape(tier_why) << "): $\\Delta x = " << spec.run.dx
       << "$~m, " << json_field(rj, "fluid_particles") << " fluid and " << json_field(rj, "wall_particles")
       << " wall particles, " << json_field(rj, "steps") << " steps to $t = " << json_field(rj, "t") << "$~s, "
       << num(std::atof(json_field(rj, "wall_seconds").c_str())) << "~s wall on " << json_field(rj, "threads")
       << " thread(s)" << (reused ? " (cached run)" : "") << "; run git " << json_field(rj, "git_sha")
       << ", configuration hash \\texttt{" << hash << "}. Scaling: $T = t\\sqrt{" << f_g << " g/L}$, $L = " << L
       << "$~m (" << harness::latex_escape(scaling_why) << ").\n";
  log.flush();
  std::cout << "validate-case " << spec.id << ": " << log.records().size() - static_cast<std::size_t>(log.failures())
            << " passed, " << log.failures() << " failed (data in " << out << ")\n";
  return log.failures() == 0 ? 0 : 1;
}

}  // namespace sph::app
