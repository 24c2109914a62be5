//! \file flat_plate_study.cpp
//! \brief `slamsph flat-plate-study DIR --tier default|paper --out OUT [--threads N]`: the flat-plate validation
//! (cases.md §A, Ma et al. 2016): DIR/plate.toml with and without air, over plate lengths and a dx ladder
//! (DIR/study.toml), each through run::run_case (cached by configuration hash). Per run: peak force, its time, impulse,
//! FWHM, 10-90 % rise, peak centre pressure and escaping air speed before contact, timed from the instant the plate
//! bottom reaches the undisturbed water level. Writes series/metrics .dat files and check records (suite = id).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/commands.hpp"
#include "app/study_cli.hpp"
#include "app/run_summary.hpp"
#include "app/setup_check.hpp"
#include "app/validate_data.hpp"
#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/convergence.hpp"
#include "harness/latex.hpp"
#include "io/table_reader.hpp"
#include "run/runner.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;

using validate::read_table;
using validate::Table;

struct Metrics {
  double t0 = NAN;             // impact instant (raw time) [s]
  double F_peak = NAN, t_F = NAN, impulse = NAN, fwhm = NAN, rise = NAN;  // [N], [s], [N s], [s], [s]
  double p_peak = NAN, t_p = NAN;  // centre pressure [Pa]
  double air_speed = NAN;      // max air speed before contact [m/s]
  double wall = NAN;
  double F_noise = NAN, p_noise = NAN;  // RMS of the signal minus its box average over noise_width, t >= t0 [N], [Pa]
};

using validate::noise_rms;

//! Where the builder placed water and plate on the particle lattice: the water surface and the plate bottom at
//! t = 0 (its named points "water_level" and "lowest").
struct Lattice {
  Real y_surface, y_bottom0;
};
Lattice lattice(const run::CaseSpec& spec) {
  const auto pts = validate::builder_points(spec);
  return {pts.at("water_level").at(1), pts.at("lowest").at(1)};
}

//! One configuration of the study: the case with `overrides` (its centre probe is the builder's point "lowest", the
//! centre of the plate's bottom face wherever the lattice puts the plate).
run::CaseSpec plate_spec(const std::string& case_file, const std::vector<std::string>& overrides) {
  return run::load_case(case_file, overrides);
}

//! Runs (or reuses) one configuration and measures it.
Metrics run_and_measure(const std::string& case_file, const std::vector<std::string>& overrides, const fs::path& out,
                        const StudyCli& cli, double noise_width, double impulse_after) {
  const run::CaseSpec spec = plate_spec(case_file, overrides);
  const Real dx = spec.run.dx;
  const auto [y_surface, y_bottom0] = lattice(spec);
  const std::string hash = io::fnv1a_hex(run::resolved_text(spec));
  const bool cached = run::cached_run_status(out.string(), hash) == "completed";
  validate::mark_used(out.string());
  if (!cached) {
    const run::RunOptions opt = cli.run_options(out.string());
    std::cout << "flat-plate-study: running " << out.filename().string() << " (dx = " << dx << " m)" << std::endl;
    run::run_resumable(spec, opt, "flat-plate-study");
    write_run_summary(opt.out_dir);
  }
  Metrics m;
  const Table bodies = read_table((out / "bodies.csv").string()), probes = read_table((out / "probes.csv").string()),
              diag = read_table((out / "diagnostics.csv").string());
  const std::size_t c_t = bodies.col("t"), c_y = bodies.col("y_c"), c_F = bodies.col("F_y_total");
  const double y_c0 = bodies.rows.front()[static_cast<std::size_t>(c_y)] -
                      bodies.rows.front()[static_cast<std::size_t>(c_t)] * spec.bodies[0].velocity[1];
  // impact: bottom = y_c - (y_c0 - y_bottom0) reaches y_surface (linear between samples)
  for (std::size_t i = 1; i < bodies.rows.size() && std::isnan(m.t0); ++i) {
    const double b1 = bodies.rows[i][static_cast<std::size_t>(c_y)] - (y_c0 - y_bottom0) - y_surface;
    const double b0 = bodies.rows[i - 1][static_cast<std::size_t>(c_y)] - (y_c0 - y_bottom0) - y_surface;
    if (b0 > 0 && b1 <= 0) {
      const double t_a = bodies.rows[i - 1][static_cast<std::size_t>(c_t)], t_b = bodies.rows[i][static_cast<std::size_t>(c_t)];
      m.t0 = t_a + (t_b - t_a) * b0 / (b0 - b1);
    }
  }
  // the force pulse: peak, 10-90 % rise and FWHM (crossings interpolated, validate::pulse), the impulse from the
  // start to impulse_after past the impact instant (the same time after impact in every run of the study)
  validate::Curve F;
  for (const auto& r : bodies.rows) F.x.push_back(r[c_t]), F.y.push_back(r[c_F]);
  const validate::Pulse P = validate::pulse(F, {-1e300, 1e300});
  m.F_peak = P.peak;
  m.t_F = P.x_peak;
  m.fwhm = P.fwhm;
  m.rise = P.rise;
  if (!(m.t0 + impulse_after <= spec.run.t_end))
    throw InputError("study.toml: study.impulse_after_impact = " + harness::fmt(impulse_after, 6) + " s runs past the end of " + out.string() +
                     " (impact at " + harness::fmt(m.t0, 6) + " s, t_end = " + harness::fmt(spec.run.t_end, 6) + " s)");
  m.impulse = validate::impulse(F, {0.0, m.t0 + impulse_after});
  const std::size_t c_pt = probes.col("t"), c_pc = probes.col("p_centre");
  m.p_peak = -1e300;
  for (const auto& r : probes.rows)
    if (std::isfinite(r[static_cast<std::size_t>(c_pc)]) && r[static_cast<std::size_t>(c_pc)] > m.p_peak) {
      m.p_peak = r[static_cast<std::size_t>(c_pc)];
      m.t_p = r[static_cast<std::size_t>(c_pt)];
    }
  if (spec.phases.size() > 1 && spec.geometry["air_height"].value_or(0.0) > 0.0) {
    const std::size_t c_dt = diag.col("t"), c_ua = diag.col("u_max_" + spec.phases[1].name);
    m.air_speed = 0;
    for (const auto& r : diag.rows)
      if (r[static_cast<std::size_t>(c_dt)] < m.t0) m.air_speed = std::max(m.air_speed, r[static_cast<std::size_t>(c_ua)]);
  }
  {
    validate::Curve p;
    for (const auto& r : probes.rows) p.x.push_back(r[c_pt]), p.y.push_back(r[c_pc]);
    m.F_noise = noise_rms(F, m.t0, noise_width);
    m.p_noise = noise_rms(p, m.t0, noise_width);
  }
  // the series with the impact-time origin, for the figures
  std::ofstream s(out / "series.dat");
  s << "# flat plate " << spec.id << ", dx = " << dx << " m, impact at t0 = " << m.t0 << " s (raw), git " << kGitSha
    << "\n# t-t0[s] F_y_total[N] v_c[m/s] (from bodies.csv; probes.csv holds p_centre)\n";
  const std::size_t c_v = bodies.col("v_c");
  for (const auto& r : bodies.rows)
    s << r[static_cast<std::size_t>(c_t)] - m.t0 << " " << r[static_cast<std::size_t>(c_F)] << " " << r[static_cast<std::size_t>(c_v)] << "\n";
  std::ofstream ps(out / "pressure.dat");
  ps << "# centre pressure, t0 = " << m.t0 << " s\n# t-t0[s] p_centre[Pa] (nan: dry)\n";
  for (const auto& r : probes.rows) ps << r[static_cast<std::size_t>(c_pt)] - m.t0 << " " << r[static_cast<std::size_t>(c_pc)] << "\n";
  return m;
}

//! The particles near the plate at the snapshots nearest to t0 + times[k] as PREFIX<k>.dat:
//! x y p phase (0 water, 1 air, 2 dummy), within one plate length of the plate centre sideways and half a
//! length up and down (the window of the pictures).
void write_fields(const fs::path& run, double t0, const std::vector<double>& times, const run::CaseSpec& base,
                  const fs::path& prefix) {
  const auto files = validate::snapshot_files(run.string());
  if (files.empty() || std::isnan(t0)) return;
  const double W = base.geometry["tank_width"].value<double>().value();
  const double l = base.geometry["plate_length"].value<double>().value();
  const double H = base.geometry["water_depth"].value<double>().value();
  for (std::size_t k = 0; k < times.size(); ++k) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < files.size(); ++i)
      if (std::fabs(files[i].first - t0 - times[k]) < std::fabs(files[best].first - t0 - times[k])) best = i;
    const validate::Snapshot snap = validate::read_snapshot(files[best].second, files[best].first);
    std::ofstream fo(prefix.string() + std::to_string(k) + ".dat");
    fo << "# flat plate " << run.filename().string() << ": particles at t-t0 = " << files[best].first - t0 << " s (asked "
       << times[k] << " s; t0 = " << t0 << " s, the plate bottom at the still-water level), git " << kGitSha
       << "\n# x[m] y[m] p[Pa] phase(0 water, 1 air, 2 dummy)\n";
    auto inside = [&](double x, double y) { return std::fabs(x - 0.5 * W) < l && std::fabs(y - H) < 0.5 * l; };
    for (std::size_t i = 0; i < snap.phase.size(); ++i)
      if (inside(snap.x[3 * i], snap.x[3 * i + 1])) fo << snap.x[3 * i] << " " << snap.x[3 * i + 1] << " " << snap.p[i] << " " << snap.phase[i] << "\n";
    for (std::size_t i = 0; i < snap.wall_x.size() / 3; ++i)
      if (inside(snap.wall_x[3 * i], snap.wall_x[3 * i + 1])) fo << snap.wall_x[3 * i] << " " << snap.wall_x[3 * i + 1] << " nan 2\n";
  }
}

void write_metrics_header(std::ofstream& o, const std::string& what) {
  o << "# slamsph flat-plate study: " << what << ", git " << kGitSha << "\n"
    << "# run l[m] dx[m] F_peak[N] t_F-t0[s] impulse[N s] fwhm[s] rise_10_90[s] p_peak[Pa] t_p-t0[s] air_speed_before_contact[m/s] t0[s]"
       " F_noise[N] p_noise[Pa] (noise: RMS after t0 of the signal minus its box average over [shifting_effect] noise_width)\n";
}
void write_metrics(std::ofstream& o, const std::string& run, double l, double dx, const Metrics& m) {
  o << run << " " << l << " " << dx << " " << m.F_peak << " " << m.t_F - m.t0 << " " << m.impulse << " " << m.fwhm << " "
    << m.rise << " " << m.p_peak << " " << m.t_p - m.t0 << " " << m.air_speed << " " << m.t0 << " " << m.F_noise << " " << m.p_noise << "\n";
}


}  // namespace

int run_flat_plate_study(const Args& args) {
  const StudyCli cli = parse_study_cli(args, "flat-plate-study", {}, {"--setup-only"});
  if (cli.help) {
    std::cout << "usage: slamsph flat-plate-study DIR --tier default|paper --out OUT [--threads N] [--wall-time S]\n"
                 "  --wall-time S: the runs stop with a checkpoint S seconds after the start (exit 5); the same command continues them\n"
                 "  --setup-only: build the initial state of every run of the study at this tier, take no step, write nothing\n"
                 "  (--out not needed): exit 0 when all would start, 2 with the set-up error otherwise\n";
    return 0;
  }
  const std::string &dir = cli.dir, &tier = cli.tier, &out = cli.out;
  const toml::table study = toml::parse_file((fs::path(dir) / "study.toml").string());
  io::TableReader top(study, "");
  io::TableReader head(*top.table("study", true), "study");
  head.choice("driver", std::nullopt, {"flat-plate-study"});
  const std::string case_file = (fs::path(dir) / head.string("case", std::nullopt)).string();
  const toml::table* tiers = top.table("tiers", true);
  io::TableReader tr(*io::TableReader(*tiers, "tiers").table(tier, true), "tiers." + tier);
  const double dx = tr.real("dx", std::nullopt, 1e-5, 1);
  const double length_dx = tr.real("length_dx", std::nullopt, 1e-5, 1);
  const std::vector<double> ladder = tr.reals("ladder", std::nullopt, 3, 1e-5, 1);
  for (std::size_t k = 1; k < ladder.size(); ++k)  // the Richardson extrapolation takes the rungs coarse to fine
    if (!(ladder[k] < ladder[k - 1]))
      throw InputError("study.toml: tiers." + tier + ".ladder must decrease (coarse to fine): " + harness::fmt(ladder[k], 6) + " m after " +
                       harness::fmt(ladder[k - 1], 6) + " m");
  // one start gap on every rung (the builder snaps the gap to the lattice: it must be a whole number of every dx)
  const double ladder_gap = tr.real("ladder_gap", std::nullopt, 1e-5, 1);
  for (double h : ladder)
    if (std::fabs(ladder_gap / h - std::round(ladder_gap / h)) > 1e-6)
      throw InputError("study.toml: tiers." + tier + ".ladder_gap = " + harness::fmt(ladder_gap, 6) + " m is not a whole number of the ladder's dx = " +
                       harness::fmt(h, 6) + " m (every rung must start from the same gap)");
  const double impulse_after = io::TableReader(*top.table("study", true), "study").real("impulse_after_impact", std::nullopt, 0.0, 1.0);
  top.table("lengths", true);  // [lengths] and [noair] are read directly below; mark them as known
  top.table("noair", true);
  top.table("shifting_effect", true);
  // [fields]: pressure-field pictures of the air / no-air pair at the tier's dx (nearest snapshots)
  std::vector<double> field_times;
  std::vector<std::string> field_output;
  if (const toml::table* ft = top.table("fields", false)) {
    io::TableReader fr(*ft, "fields");
    field_times = fr.real_list("times", std::vector<Real>{}, -1.0, 1.0);
    char b[64];
    std::snprintf(b, sizeof b, "run.output_interval=%.17g", fr.real("output_interval", std::nullopt, 1e-7, 1.0));
    field_output = {b};
    fr.finish();
  }
  std::vector<std::string> shift_off;
  for (const auto& n : *study["shifting_effect"]["overrides"].as_array()) shift_off.push_back(n.value<std::string>().value());
  const double noise_width = study["shifting_effect"]["noise_width"].value<double>().value_or(0.0);
  if (!(noise_width > 0)) throw InputError("study.toml: shifting_effect.noise_width must be a time > 0 [s]");
  std::vector<double> lengths;
  for (const auto& n : *study["lengths"]["l"].as_array()) lengths.push_back(n.value<double>().value());
  std::vector<std::string> noair;
  for (const auto& n : *study["noair"]["overrides"].as_array()) noair.push_back(n.value<std::string>().value());
  io::TableReader ck(*top.table("checks", true), "checks");

  const run::CaseSpec base = run::load_case(case_file, {});
  auto set_dx = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "run.dx=%.17g", v);
    return std::string(b);
  };
  auto set_l = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "geometry.plate_length=%.17g", v);
    return std::string(b);
  };
  auto set_gap = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "geometry.gap=%.17g", v);
    return std::string(b);
  };
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const double l0 = base.geometry["plate_length"].value<double>().value();
  // the runs at (l0, dx) write snapshots at [fields].output_interval, in every part that uses them (one folder, one hash)
  auto snaps = [&](double l, double h) { return l == l0 && h == dx ? field_output : std::vector<std::string>{}; };
  if (cli.flags.count("--setup-only")) {  // every configuration the parts below run, in their order
    auto check = [&](const std::string& what, const std::vector<std::string>& ov) {
      const std::string built = check_setup(plate_spec(case_file, ov));
      std::cout << "flat-plate-study " << dir << " --tier " << tier << ": " << what << " sets up (" << built << ")" << std::endl;
    };
    check("air, l0", with({set_dx(dx)}, snaps(l0, dx)));
    check("no air, l0", with(with({set_dx(dx)}, noair), snaps(l0, dx)));
    for (double l : lengths) {
      check("air, l = " + harness::fmt(l), with({set_dx(length_dx), set_l(l)}, snaps(l, length_dx)));
      check("no air, l = " + harness::fmt(l), with(with({set_dx(length_dx), set_l(l)}, noair), snaps(l, length_dx)));
    }
    for (double h : ladder) check("ladder dx = " + harness::fmt(h), with({set_dx(h), set_gap(ladder_gap)}, snaps(l0, h)));
    check("no shifting", with({set_dx(dx)}, shift_off));
    return 0;
  }
  if (cli.out.empty()) throw InputError("usage: slamsph flat-plate-study DIR --tier default|paper --out OUT");
  harness::CheckLog log(base.id);
  fs::create_directories(out);

  {
    std::ofstream t(fs::path(out) / "tier.tex");
    t << "\\textbf{Tier \\texttt{" << tier << "}}: air vs no air at $\\Delta x = " << 1e3 * dx << "$~mm; plate lengths at $\\Delta x = "
      << 1e3 * length_dx << "$~mm; ladder $\\Delta x = " << 1e3 * ladder[0] << ", " << 1e3 * ladder[1] << ", " << 1e3 * ladder[2]
      << "$~mm" << (tier == "paper" ? " (the paper's)." : " (coarser than the paper's 2~mm: same physics; \\texttt{make validate TIER=paper} runs 2~mm and the ladder 3, 2, 1.5~mm).")
      << "\n";
  }
  // 1. air vs no air at the tier's dx
  std::ofstream mt(fs::path(out) / "metrics.dat");
  write_metrics_header(mt, "air vs no air, tier " + tier);
  // run folders are named by configuration, so that a configuration shared by two parts runs once
  auto run_dir = [&](bool with_air, double l, double h) {
    return fs::path(out) / ((with_air ? "air" : "noair") + std::string("_l") + harness::fmt(l, 4) + "_dx" + harness::fmt(h, 4));
  };
  const Metrics air = run_and_measure(case_file, with({set_dx(dx)}, snaps(l0, dx)), run_dir(true, l0, dx), cli, noise_width, impulse_after);
  const Metrics dry = run_and_measure(case_file, with(with({set_dx(dx)}, noair), snaps(l0, dx)), run_dir(false, l0, dx), cli, noise_width, impulse_after);
  write_fields(run_dir(true, l0, dx), air.t0, field_times, base, fs::path(out) / "field_air_");
  write_fields(run_dir(false, l0, dx), dry.t0, field_times, base, fs::path(out) / "field_noair_");
  write_metrics(mt, "air", l0, dx, air);
  write_metrics(mt, "noair", l0, dx, dry);
  log.at_least("peak force without air / with air", dry.F_peak / air.F_peak, 1.0, ck.string("air_lowers_peak_force", std::nullopt));
  log.at_least("pulse width (FWHM) with air / without", air.fwhm / dry.fwhm, 1.0, ck.string("air_widens_pulse", std::nullopt));
  log.at_least("escaping air speed before contact [m/s]", air.air_speed, ck.real("escaping_air_min_speed", std::nullopt, 0, 1e4),
               "paper Fig. 2 (QUOTE): the air escapes from under the plate faster than 100 m/s just before contact");

  // 2. plate-length study (Table 1 analogue)
  std::ofstream lt(fs::path(out) / "lengths.dat");
  write_metrics_header(lt, "plate lengths at dx = " + harness::fmt(length_dx));
  std::vector<double> F_air, F_dry, reduction;
  for (double l : lengths) {
    const Metrics a = run_and_measure(case_file, with({set_dx(length_dx), set_l(l)}, snaps(l, length_dx)), run_dir(true, l, length_dx),
                                      cli, noise_width, impulse_after);
    const Metrics d = run_and_measure(case_file, with(with({set_dx(length_dx), set_l(l)}, noair), snaps(l, length_dx)),
                                      run_dir(false, l, length_dx), cli, noise_width, impulse_after);
    write_metrics(lt, "air", l, length_dx, a);
    write_metrics(lt, "noair", l, length_dx, d);
    F_air.push_back(a.F_peak);
    F_dry.push_back(d.F_peak);
    reduction.push_back(100.0 * (d.F_peak - a.F_peak) / d.F_peak);
  }
  bool grows = true, red_grows = true;
  for (std::size_t k = 1; k < lengths.size(); ++k) {
    grows = grows && F_air[k] > F_air[k - 1] && F_dry[k] > F_dry[k - 1];
    red_grows = red_grows && reduction[k] > reduction[k - 1];
  }
  log.holds("peak force grows with plate length (air and no air)", grows, ck.string("force_grows_with_length", std::nullopt));
  log.holds("air reduction of the peak force grows with l", red_grows, ck.string("reduction_grows_with_length", std::nullopt));
  log.near("air reduction of the peak force at l = 0.5 m [%]", reduction.back(), ck.real("reduction_l05", std::nullopt, 0, 100),
           ck.real("reduction_l05_tol", std::nullopt, 0, 100),
           "paper Table 1 (QUOTE, its own SPH at dx = 2 mm): 45.8 %; tolerance: code-to-code at a coarser dx (study.toml)");

  // 3. resolution ladder with air: observed order and GCI (reported)
  std::ofstream gt(fs::path(out) / "ladder.dat");
  write_metrics_header(gt, "resolution ladder with air");
  std::vector<double> Fp, Pp, Im;
  std::string starts;  // each rung's start gap (on the lattice), impact instant and force-peak time: what the rungs share
  const double gap0 = base.geometry["gap"].value<double>().value();
  for (double h : ladder) {
    // the ladder's own start gap (a whole number of every dx); a rung whose gap is the case's shares its folder
    const std::vector<std::string> ov = with({set_dx(h), set_gap(ladder_gap)}, snaps(l0, h));
    const fs::path rd = ladder_gap == gap0 ? run_dir(true, l0, h) : fs::path(run_dir(true, l0, h).string() + "_gap" + harness::fmt(ladder_gap, 4));
    const Metrics m = run_and_measure(case_file, ov, rd, cli, noise_width, impulse_after);
    write_metrics(gt, "air", l0, h, m);
    const Lattice lat = lattice(plate_spec(case_file, ov));
    starts += std::string(starts.empty() ? "" : "; ") + harness::fmt(1e3 * h, 3) + "~mm: gap " + harness::fmt(1e3 * (lat.y_bottom0 - lat.y_surface), 3) +
              "~mm, impact at " + harness::fmt(1e3 * m.t0, 3) + "~ms, force peak at $t_0" + (m.t_F < m.t0 ? "-" : "+") +
              harness::fmt(1e3 * std::fabs(m.t_F - m.t0), 3) + "$~ms";
    Fp.push_back(m.F_peak);
    Pp.push_back(m.p_peak);
    Im.push_back(m.impulse);
  }
  std::ofstream gci_out(fs::path(out) / "gci.tex");
  gci_out << "\\begin{tabular}{lrrrrr}\\hline quantity & $\\Delta x_1$ & $\\Delta x_2$ & $\\Delta x_3$ & observed order & GCI$_{fine}$\\\\\\hline\n";
  for (const auto& [name, v] : {std::pair<std::string, std::vector<double>*>{"peak force [N]", &Fp}, {"peak centre pressure [Pa]", &Pp}, {"impulse [N s]", &Im}}) {
    const harness::Richardson rg = harness::richardson(ladder, *v);
    gci_out << name << " & " << harness::fmt((*v)[0], 4) << " & " << harness::fmt((*v)[1], 4) << " & " << harness::fmt((*v)[2], 4) << " & "
            << (rg.diverging ? std::string("diverging") : harness::fmt(rg.order, 3) + (rg.oscillatory ? " (oscillatory)" : "")) << " & "
            << (std::isfinite(rg.gci_fine) ? harness::fmt(100 * rg.gci_fine, 3) + "\\,\\%" : std::string("--")) << "\\\\\n";
  }
  gci_out << "\\hline\\end{tabular}\n\n\\medskip{\\raggedright\\footnotesize Every rung starts from the same gap (\\texttt{ladder\\_gap}, a whole "
             "number of every $\\Delta x$: the builder puts the plate on the lattice) and the impulse runs to $t_0 + "
          << harness::fmt(1e3 * impulse_after, 3) << "$~ms on every rung (" << starts << "): rungs started from different snapped gaps, or integrated to the run's "
             "end, would give orders that are not evidence of convergence.\\par}\n";
  // 4. what the particle shifting changes: the air run at the tier's dx without it (reported)
  {
    const Metrics off = run_and_measure(case_file, with({set_dx(dx)}, shift_off), fs::path(out) / ("air_noshift_dx" + harness::fmt(dx, 4)),
                                        cli, noise_width, impulse_after);
    std::ofstream st(fs::path(out) / "shifting.dat");
    write_metrics_header(st, "air, with (the case) and without particle shifting, tier " + tier);
    write_metrics(st, "shifting", l0, dx, air);
    write_metrics(st, "no_shifting", l0, dx, off);
    std::ofstream tex(fs::path(out) / "shifting.tex");
    auto row = [&](const std::string& name, const Metrics& m) {
      tex << name << " & " << harness::fmt(m.F_peak / 1e3, 4) << " & " << harness::fmt(1e3 * (m.t_F - m.t0), 3) << " & "
          << harness::fmt(m.impulse, 4) << " & " << harness::fmt(m.F_noise / 1e3, 3) << " & " << harness::fmt(m.p_peak / 1e6, 4) << " & "
          << harness::fmt(m.p_noise / 1e3, 3) << "\\\\\n";
    };
    tex << "\\begin{tabular}{lrrrrrr}\\toprule run & $F_{peak}$ [kN] & $t_F - t_0$ [ms] & impulse [N\\,s] & $F$ noise [kN] & "
           "$p_{peak}$ [MPa] & $p$ noise [kPa]\\\\\\midrule\n";
    row("multiphase shifting (the case)", air);
    row("no shifting", off);
    tex << "\\bottomrule\\end{tabular}\n";
  }
  // 5. drop-in experimental data (cases.md): compared when the file is present, "not bundled" otherwise
  {
    std::ofstream tex(fs::path(out) / "data.tex");
    for (const toml::table* d : top.tables("data")) {
      io::TableReader r(*d, "data");
      const std::string series = r.choice("series", std::nullopt, {"pressure_centre", "force"});
      const std::string file = r.string("file", std::nullopt);
      const double tol = r.real("rel_tol", std::nullopt, 0.0, 10.0, true);
      const std::string why = r.string("why", std::nullopt);
      r.finish();
      if (!fs::exists(file)) {
        tex << "\\texttt{" << harness::latex_escape(series) << "}: \\textbf{reference data not bundled} (\\texttt{"
            << harness::latex_escape(file) << "} absent): no comparison with the experiment.\\par\n";
        continue;
      }
      const validate::Curve ref = validate::read_csv(file);
      double ref_peak, ref_t;
      validate::peak(ref, {-1e9, 1e9}, ref_peak, ref_t);
      const double sim_peak = series == "force" ? air.F_peak : air.p_peak;
      log.near_rel("air, dx = " + harness::fmt(dx) + ": peak " + series + " vs experiment", sim_peak, ref_peak, tol, why);
      tex << "\\texttt{" << harness::latex_escape(series) << "}: compared with \\texttt{" << harness::latex_escape(file) << "}.\\par\n";
      std::ofstream e(fs::path(out) / ("exp_" + series + ".dat"));  // for the figures: whitespace columns, provenance kept
      for (const auto& hline : ref.header) e << hline << "\n";
      e << "# " << ref.x_name << " " << ref.y_name << "\n";
      for (std::size_t k = 0; k < ref.x.size(); ++k) e << ref.x[k] << " " << ref.y[k] << "\n";
    }
  }
  top.finish();
  std::cout << "flat-plate-study " << base.id << ": " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
  return log.failures() > 0 ? 1 : 0;
}

}  // namespace sph::app
