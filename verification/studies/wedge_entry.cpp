//! \file wedge_entry.cpp
//! \brief Verification study wedge_entry (docs/cases.md §E): a symmetric wedge driven at constant V into
//! still water without gravity (wedge.toml, builder wedge_2d) against Wagner's theory and the similarity solution
//! (exact/wedge_entry.hpp). Per deadrise and spacing of checks.toml, from `sample_from` t_end: Cp against z/(V t),
//! Cp_max, its position, F/(rho V^3 t), the collapse. make verify runs `dx`; make verify-full `dx_full` (observed
//! order and GCI, harness/convergence.hpp) and the variants. Bounds and reasons: checks.toml.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/validate_data.hpp"
#include "core/error.hpp"
#include "exact/wedge_entry.hpp"
#include "harness/checks.hpp"
#include "harness/convergence.hpp"
#include "harness/latex.hpp"
#include "harness/study_args.hpp"
#include "io/table_reader.hpp"
#include "kernels/gaussian.hpp"
#include "run/runner.hpp"
#include "version.hpp"

namespace fs = std::filesystem;
using sph::Real;
using sph::harness::fmt;

namespace {

//! One deadrise of checks.toml: its geometry keys, the references' tolerances.
struct Angle {
  double beta_deg = 0, c_end = 0, tank_width = 0, water_depth = 0, half_breadth = 0, height = 0;
  double cp_rel_tol = 0;
  std::string cp_why;
  std::vector<double> dx;  //!< this tier's rungs, coarse to fine
  double dx_default = 0;   //!< the default tier's (finest) rung: the variants run there
  std::string tag() const { return "b" + fmt(beta_deg); }
};

//! What the study measures of one run (means over the sampled snapshots).
struct Measures {
  double cp_max = NAN, cp_spread = NAN, z_max = NAN, c_ratio = NAN, force = NAN;
  double cp_sensor = NAN, cp_particle = NAN, cp_dummy = NAN;  //!< the peak as the other readings see it
  double asym = NAN;  //!< the largest |right - left| / mean of the face peaks over the samples
  int samples = 0;
};

//! The wedge's right face at time t: apex and unit vectors along the face and out of the body into the water.
struct Face {
  Eigen::Vector2d apex, e_t, e_n;
  double length;
};

//! The four readings of the pressure at a face point x: the probe's Shepard mean of the fluid
//! within the support (io/probes.hpp), the largest fluid-particle pressure within h, the Shepard mean of the body's
//! dummy pressures (Eq. 9) within h; the sensor is the probe's reading averaged over a face segment (see below).
struct Reading {
  double probe = NAN, particle = NAN, dummy = NAN;
};
Reading read_point(const sph::app::validate::Snapshot& s, const std::vector<std::size_t>& near, const std::vector<std::size_t>& dummies,
                   const Eigen::Vector2d& x, const sph::kernels::Gaussian<2>& W, double h, double rho0_dx2, double min_sum) {
  double sw = 0, spw = 0, p_max = -1e300, dw = 0, dpw = 0;
  const double r_max = W.support_radius();
  for (std::size_t i : near) {
    const double r = std::hypot(s.x[3 * i] - x[0], s.x[3 * i + 1] - x[1]);
    if (r >= r_max) continue;
    const double wv = W.W(r) * rho0_dx2 / s.rho[i];
    sw += wv, spw += wv * s.p[i];
    if (r < h) p_max = std::max(p_max, s.p[i]);
  }
  for (std::size_t i : dummies) {
    const double r = std::hypot(s.wall_x[3 * i] - x[0], s.wall_x[3 * i + 1] - x[1]);
    if (r >= h) continue;
    dw += W.W(r), dpw += W.W(r) * s.wall_p[i];
  }
  Reading out;
  if (sw >= min_sum && sw > 0) out.probe = spw / sw;
  if (p_max > -1e300) out.particle = p_max;
  if (dw > 0 && std::isfinite(out.probe)) out.dummy = dpw / dw;  // dummies of the wetted part only
  return out;
}

//! The peak of each reading on one face, Cp, and the probe peak's position along the face [m].
struct Peaks {
  double probe = -1e300, sensor = -1e300, particle = -1e300, dummy = -1e300, s_probe = NAN;
};

//! The indices of the particles (positions `x`, 3 per particle) within `reach` of the face segment.
std::vector<std::size_t> near_face(const std::vector<double>& x, const std::vector<double>* phase, const Face& f, double reach) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; 3 * i < x.size(); ++i) {
    if (phase && (*phase)[i] != 0) continue;
    const Eigen::Vector2d r(x[3 * i] - f.apex[0], x[3 * i + 1] - f.apex[1]);
    const double a = r.dot(f.e_t), n = r.dot(f.e_n);
    if (a > -reach && a < f.length + reach && n > -reach && n < reach) out.push_back(i);
  }
  return out;
}

//! The measures of one snapshot at time t after contact: the profile of both faces is appended to `prof`.
struct Sample {
  double cp_max = NAN, z_max = NAN, c_ratio = NAN, cp_sensor = NAN, cp_particle = NAN, cp_dummy = NAN;
  double asym = NAN;  //!< |right - left| / mean of the probe's face peaks
};
Sample measure_snapshot(const sph::app::validate::Snapshot& s, double t, const Eigen::Vector2d& apex0, const sph::run::CaseSpec& spec,
                        const sph::exact::Wagner& wag, double sensor_d, std::ostream& prof) {
  const double V = -spec.bodies[0].velocity[1], dx = spec.run.dx, beta = wag.beta, rho0 = spec.phases[0].rho0;
  const double h = spec.numerics.h_over_dx * dx;
  const sph::kernels::Gaussian<2> W(h);
  const double q = 0.5 * rho0 * V * V, L = spec.geometry["half_breadth"].value<double>().value() / std::cos(beta);
  const double ds = 0.25 * dx;
  const int half_sensor = static_cast<int>(std::lround(0.5 * sensor_d / ds));
  Sample out{0, 0, 0, 0, 0, 0, 0};
  double peak_side[2] = {0, 0};
  for (int side : {1, -1}) {
    const Face f{apex0 - Eigen::Vector2d(0, V * t), Eigen::Vector2d(side * std::cos(beta), std::sin(beta)),
                 Eigen::Vector2d(side * std::sin(beta), -std::cos(beta)), L};
    const std::vector<std::size_t> near = near_face(s.x, &s.phase, f, W.support_radius());
    const std::vector<std::size_t> dummies = near_face(s.wall_x, nullptr, f, h);
    std::vector<Reading> r;
    for (double a = 0; a < f.length; a += ds)
      r.push_back(read_point(s, near, dummies, f.apex + a * f.e_t, W, h, rho0 * dx * dx, spec.numerics.probe_min_kernel_sum));
    Peaks pk;
    for (std::size_t k = 0; k < r.size(); ++k) {
      double sum = 0;  // the sensor: the probe's reading averaged over [s - d/2, s + d/2], no data counted as ambient
      int n = 0;
      for (long j = static_cast<long>(k) - half_sensor; j <= static_cast<long>(k) + half_sensor; ++j, ++n)
        if (j >= 0 && j < static_cast<long>(r.size()) && std::isfinite(r[static_cast<std::size_t>(j)].probe)) sum += r[static_cast<std::size_t>(j)].probe;
      const double a = static_cast<double>(k) * ds, sensor = std::isfinite(r[k].probe) ? sum / n : NAN;
      prof << t << " " << side << " " << a << " " << a * std::sin(beta) / (V * t) - 1.0 << " " << r[k].probe / q << " " << sensor / q
           << " " << r[k].particle / q << " " << r[k].dummy / q << "\n";
      if (std::isfinite(r[k].probe) && r[k].probe > pk.probe) pk.probe = r[k].probe, pk.s_probe = a;
      if (std::isfinite(sensor)) pk.sensor = std::max(pk.sensor, sensor);
      if (std::isfinite(r[k].particle)) pk.particle = std::max(pk.particle, r[k].particle);
      if (std::isfinite(r[k].dummy)) pk.dummy = std::max(pk.dummy, r[k].dummy);
    }
    peak_side[side > 0 ? 0 : 1] = pk.probe;
    out.cp_max += 0.5 * pk.probe / q, out.cp_sensor += 0.5 * pk.sensor / q;
    out.cp_particle += 0.5 * pk.particle / q, out.cp_dummy += 0.5 * pk.dummy / q;
    out.z_max += 0.5 * (pk.s_probe * std::sin(beta) / (V * t) - 1.0);
    out.c_ratio += 0.5 * pk.s_probe * std::cos(beta) / wag.c(V, t);
    prof << "\n";
  }
  prof << "\n";
  out.asym = std::fabs(peak_side[0] - peak_side[1]) / (0.5 * (peak_side[0] + peak_side[1]));
  return out;
}

//! The study's settings from checks.toml.
struct Setup {
  bool full = false;  //!< make verify-full: the ladder, the variants and the references' checks
  double sample_from = 0, sensor_d = 0;
  sph::harness::Bound symmetry;
  std::string case_file, out;
};

//! Runs (or reuses: the same configuration and solver hash, completed) one run of angle `a` at spacing dx with the
//! extra settings `extra` (a variant), into OUT/<tag>_dx<dx><suffix>, and measures it.
Measures run_and_measure(const Angle& a, double dx, const std::vector<std::string>& extra, const std::string& suffix, const Setup& st) {
  const sph::exact::Wagner wag{a.beta_deg * M_PI / 180.0};
  const double V = 1.0;  // the case file's speed (checked below)
  const double t_end = a.c_end / (wag.c_dot_over_V() * V);
  std::vector<std::string> ov = {"run.dx=" + fmt(dx, 17), "run.t_end=" + fmt(t_end, 17), "run.output_interval=" + fmt(t_end / 20, 17),
                                 "geometry.deadrise_deg=" + fmt(a.beta_deg, 17), "geometry.tank_width=" + fmt(a.tank_width, 17),
                                 "geometry.water_depth=" + fmt(a.water_depth, 17), "geometry.half_breadth=" + fmt(a.half_breadth, 17),
                                 "geometry.height=" + fmt(a.height, 17),
                                 "domain.max=[" + fmt(a.tank_width + 0.1, 17) + "," + fmt(a.water_depth + a.height + 0.4, 17) + "]"};
  ov.insert(ov.end(), extra.begin(), extra.end());
  const auto spec = sph::run::load_case(st.case_file, ov);
  if (std::fabs(-spec.bodies[0].velocity[1] - V) > 1e-12 || spec.geometry["gap"].value<double>().value_or(0.0) != 0.0)
    throw sph::InputError("wedge_entry: the case file must drive the wedge at V = 1 m/s from contact (gap = 0)");
  const std::string name = a.tag() + "_dx" + fmt(dx) + suffix;
  const fs::path dir = fs::path(st.out) / name;
  const std::string hash = sph::io::fnv1a_hex(sph::run::resolved_text(spec));
  const std::string j = sph::run::read_text((dir / "run.json").string());
  if (sph::run::cached_run_status(dir.string(), hash) != "completed" ||
      j.find("\"solver_hash\": \"" + std::string(sph::kSolverHash) + "\"") == std::string::npos) {
    fs::remove_all(dir);
    sph::run::RunOptions opt;
    opt.out_dir = dir.string();
    opt.quiet = true;
    sph::run::run_case(spec, opt);
  }
  const auto pts = sph::app::validate::read_points((dir / "points.csv").string(), false);
  const Eigen::Vector2d apex0(pts.at("apex").first, pts.at("apex").second);
  const sph::app::validate::Table bodies = sph::app::validate::read_table((dir / "bodies.csv").string());
  const std::size_t c_f = bodies.col("F_y[N/m]");
  std::ofstream prof(fs::path(st.out) / ("profile_" + name + ".dat"));
  prof << "# wedge_entry: face pressure, deadrise " << a.beta_deg << " deg, dx = " << dx << " m, V = 1 m/s" << (extra.empty() ? "" : ", set:");
  for (const auto& e : extra) prof << " " << e;
  prof << ", git " << sph::kGitSha << ", solver " << sph::kSolverHash << "\n# one block per snapshot, one sub-block per face (+1 right, -1 left)\n"
       << "# Cp = (p - p_atm)/(rho V^2/2) read as: the probe (Shepard mean over the fluid in the support), a sensor of diameter "
       << st.sensor_d << " m (the probe averaged along the face), the largest fluid-particle pressure within h, the dummies' Eq. 9 pressure\n"
       << "# t[s] face[-] s[m](along the face from the apex) z/(Vt)[-] Cp_probe[-] Cp_sensor[-] Cp_particle[-] Cp_dummy[-]\n";
  std::vector<Sample> samples;
  std::vector<double> forces;
  for (const auto& [t, path] : sph::app::validate::snapshot_files(dir.string())) {
    if (t < st.sample_from * t_end - 1e-12) continue;
    samples.push_back(measure_snapshot(sph::app::validate::read_snapshot(path, t), t, apex0, spec, wag, st.sensor_d, prof));
    std::size_t best = 0;  // bodies.csv row nearest to t
    for (std::size_t i = 0; i < bodies.rows.size(); ++i)
      if (std::fabs(bodies.rows[i][0] - t) < std::fabs(bodies.rows[best][0] - t)) best = i;
    forces.push_back(bodies.rows[best][c_f] / (spec.phases[0].rho0 * V * V * V * t));
  }
  Measures m;
  m.samples = static_cast<int>(samples.size());
  if (samples.empty()) return m;
  const double n = m.samples;
  double lo = 1e300, hi = -1e300;
  m.cp_max = m.z_max = m.c_ratio = m.force = m.cp_sensor = m.cp_particle = m.cp_dummy = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& q = samples[k];
    m.cp_max += q.cp_max / n, m.z_max += q.z_max / n, m.c_ratio += q.c_ratio / n, m.force += forces[k] / n;
    m.cp_sensor += q.cp_sensor / n, m.cp_particle += q.cp_particle / n, m.cp_dummy += q.cp_dummy / n;
    lo = std::min(lo, q.cp_max), hi = std::max(hi, q.cp_max);
    m.asym = k == 0 ? q.asym : std::max(m.asym, q.asym);
  }
  m.cp_spread = (hi - lo) / m.cp_max;
  return m;
}

std::vector<Angle> read_angles(const toml::table& checks, bool full) {
  std::vector<Angle> out;
  const toml::array* arr = checks["angle"].as_array();
  if (!arr) throw sph::InputError("checks.toml: [[angle]] is missing");
  for (std::size_t k = 0; k < arr->size(); ++k) {
    sph::io::TableReader r(*arr->at(k).as_table(), "angle[" + std::to_string(k) + "]");
    Angle a;
    a.beta_deg = r.real("deadrise_deg", std::nullopt, 0.5, 60);
    a.c_end = r.real("c_end", std::nullopt, 1e-4, 10);
    a.tank_width = r.real("tank_width", std::nullopt, 1e-3, 100);
    a.water_depth = r.real("water_depth", std::nullopt, 1e-3, 100);
    a.half_breadth = r.real("half_breadth", std::nullopt, 1e-3, 100);
    a.height = r.real("height", std::nullopt, 1e-3, 100);
    a.cp_rel_tol = r.real("cp_rel_tol", std::nullopt, 0, 1);
    a.cp_why = r.string("cp_why", std::nullopt);
    const auto dx = r.real_list("dx", std::nullopt, 1e-5, 1), dx_full = r.real_list("dx_full", std::nullopt, 1e-5, 1);
    a.dx = full ? dx_full : dx;
    a.dx_default = dx.back();
    r.finish();
    out.push_back(a);
  }
  return out;
}

//! A run of the open choices or of the air: its name, its settings, why.
struct Variant {
  std::string name;
  std::vector<std::string> set;
  std::string why;
};

std::vector<Variant> read_variants(const toml::table& checks) {
  std::vector<Variant> out;
  if (const toml::array* arr = checks["variant"].as_array())
    for (std::size_t k = 0; k < arr->size(); ++k) {
      sph::io::TableReader r(*arr->at(k).as_table(), "variant[" + std::to_string(k) + "]");
      Variant v{r.string("name", std::nullopt), r.strings("set", std::vector<std::string>{}, {}), r.string("why", std::nullopt)};
      r.finish();
      if (v.set.empty()) throw sph::InputError("checks.toml: variant[" + std::to_string(k) + "] (" + v.name + ") sets nothing (allowed: one setting or more)");
      out.push_back(v);
    }
  return out;
}

double rel(double m, double ref) { return (m - ref) / ref; }
std::string pct(double x) { return fmt(100.0 * x, 3) + "\\,\\%"; }

//! The ladder of one angle: its rows in measures.dat/.tex, the checks at its finest rung, the observed orders.
Measures ladder(const Angle& a, const Setup& st, const sph::harness::Bound& collapse, sph::harness::CheckLog& log, std::ostream& tab,
                std::ostream& tex) {
  const sph::exact::Wagner wag{a.beta_deg * M_PI / 180.0};
  const auto& ref = sph::exact::similarity_row(a.beta_deg);
  std::vector<double> h, cp, zm, cr, cf;
  Measures fine, at_default;
  for (double dx : a.dx) {
    const Measures m = run_and_measure(a, dx, {}, "", st);
    tab << a.beta_deg << " " << dx << " " << a.c_end / dx << " " << m.samples << " " << m.cp_max << " " << m.cp_spread << " " << m.z_max
        << " " << m.c_ratio << " " << m.force << " " << ref.cp_max << " " << wag.cp_max_leading() << " " << wag.force_coefficient() << "\n";
    tex << fmt(a.beta_deg) << "$^\\circ$ & " << fmt(dx * 1e3) << " & " << fmt(a.c_end / dx, 3) << " & " << fmt(m.cp_max, 4) << " & "
        << pct(rel(m.cp_max, ref.cp_max)) << " & " << pct(m.cp_spread) << " & " << fmt(m.z_max, 3) << " & " << fmt(m.c_ratio, 3) << " & "
        << fmt(m.force, 4) << " & " << pct(rel(m.force, wag.force_coefficient())) << " \\\\\n";
    std::cout << "wedge_entry: beta " << a.beta_deg << " deg, dx " << dx << " m: Cp_max " << m.cp_max << " (similarity " << ref.cp_max
              << "), spread " << m.cp_spread << ", z_max/Vt " << m.z_max << ", x_peak/c_W " << m.c_ratio << ", F/(rho V^3 t) " << m.force
              << " (Wagner " << wag.force_coefficient() << ")" << std::endl;
    h.push_back(dx), cp.push_back(m.cp_max), zm.push_back(m.z_max), cr.push_back(m.c_ratio), cf.push_back(m.force);
    fine = m;
  }
  const std::string at = fmt(a.beta_deg) + " deg, dx = " + fmt(a.dx.back()) + " m (c_end/dx = " + fmt(a.c_end / a.dx.back(), 3) + ")";
  log.at_most(at + ": mirror symmetry, largest |right - left|/mean of the faces' Cp_max over the samples", fine.asym, st.symmetry.max,
              st.symmetry.why);
  if (st.full) {  // the references' checks belong to the finest rung: make verify-full
    log.near_rel(at + ": Cp_max (probe, mean over the samples) against the similarity solution", fine.cp_max, ref.cp_max, a.cp_rel_tol, a.cp_why);
    log.at_most(at + ": collapse, (max - min)/mean of Cp_max over the samples", fine.cp_spread, collapse.max, collapse.why);
  }
  if (a.dx.size() >= 3) {
    const char* names[] = {"Cp_max", "z_max/(Vt)", "x_peak/c_Wagner", "F/(rho V^3 t)"};
    const std::vector<double>* series[] = {&cp, &zm, &cr, &cf};
    for (int q = 0; q < 4; ++q) {
      const auto rr = sph::harness::richardson(h, *series[q]);
      tab << "# ladder " << a.beta_deg << " deg " << names[q] << ": observed order " << rr.order << ", GCI_fine " << rr.gci_fine
          << (rr.oscillatory ? " (oscillatory)" : "") << (rr.diverging ? " (diverging)" : "") << "\n";
      std::cout << "wedge_entry: ladder " << a.beta_deg << " deg " << names[q] << ": order " << rr.order << ", GCI " << rr.gci_fine
                << (rr.oscillatory ? " oscillatory" : "") << (rr.diverging ? " diverging" : "") << "\n";
    }
  }
  std::ofstream wagner(fs::path(st.out) / ("wagner_" + a.tag() + ".dat"));
  wagner << "# Wagner's outer solution on the face, deadrise " << a.beta_deg << " deg: Cp = 2C/sqrt(1-xi^2) - xi^2/(1-xi^2), C = "
         << wag.c_dot_over_V() << "\n# z/(Vt)[-] Cp[-] xi=x/c[-]\n";
  for (int k = 0; k < 400; ++k) {
    const double xi = 0.9999 * k / 399.0;
    wagner << wag.z_over_Vt(xi) << " " << wag.cp_outer(xi) << " " << xi << "\n";
  }
  return fine;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const sph::harness::StudyArgs args = sph::harness::parse_study_args(argc, argv, "wedge_entry");
    const char* tier_env = std::getenv("SLAMSPH_TIER");
    const bool full = tier_env && std::string(tier_env) == "full";
    sph::io::TableReader top(args.checks, "");
    Setup st;
    st.full = full;
    st.symmetry = sph::harness::read_bound(args.checks, "", "symmetry");
    st.sample_from = top.real("sample_from", std::nullopt, 0.1, 0.95);
    st.sensor_d = top.real("sensor_diameter", std::nullopt, 1e-4, 0.1);
    st.case_file = (fs::path(args.case_dir) / "wedge.toml").string();
    st.out = args.out;
    const auto collapse = sph::harness::read_bound(args.checks, "", "collapse");
    const std::vector<Angle> angles = read_angles(args.checks, full);
    const std::vector<Variant> variants = read_variants(args.checks);
    sph::harness::CheckLog log("wedge_entry");
    std::ofstream tab(fs::path(args.out) / "measures.dat"), tex(fs::path(args.out) / "measures.tex");
    tab << "# wedge_entry: measures per deadrise and spacing (means over the snapshots from " << st.sample_from
        << " t_end), git " << sph::kGitSha << ", solver " << sph::kSolverHash << ", tier " << (full ? "full" : "default")
        << "\n# beta[deg] dx[m] c_end/dx[-] samples Cp_max[-] spread[-] z_max/(Vt)[-] x_peak/c_Wagner[-] F/(rho V^3 t)[-]"
           " Cp_max_similarity[-] Cp_max_Wagner[-] F_Wagner[-]\n";
    tex << "\\begin{tabular}{rrrrrrrrrr}\\toprule\n$\\beta$ & $\\Delta x$ [mm] & $c_{\\rm end}/\\Delta x$ & $C_{p,\\max}$ & vs sim. & spread & "
           "$z_{\\max}/Vt$ & $x_{\\rm peak}/c_W$ & $F/\\rho V^3t$ & vs Wagner \\\\\\midrule\n";
    std::ofstream rd(fs::path(args.out) / "readings.tex");
    rd << "\\begin{tabular}{rrrrrrr}\\toprule\n$\\beta$ & $\\Delta x$ [mm] & similarity & probe & sensor " << fmt(st.sensor_d * 1e3)
       << "~mm & particle max & dummy (Eq.~9) \\\\\\midrule\n";
    std::vector<Measures> base;
    for (const Angle& a : angles) {
      const Measures m = ladder(a, st, collapse, log, tab, tex);
      const double ref = sph::exact::similarity_row(a.beta_deg).cp_max;
      rd << fmt(a.beta_deg) << "$^\\circ$ & " << fmt(a.dx.back() * 1e3) << " & " << fmt(ref, 4) << " & " << fmt(m.cp_max, 4) << " ("
         << pct(rel(m.cp_max, ref)) << ") & " << fmt(m.cp_sensor, 4) << " (" << pct(rel(m.cp_sensor, ref)) << ") & " << fmt(m.cp_particle, 4)
         << " (" << pct(rel(m.cp_particle, ref)) << ") & " << fmt(m.cp_dummy, 4) << " (" << pct(rel(m.cp_dummy, ref)) << ") \\\\\n";
      base.push_back(m);
    }
    tex << "\\bottomrule\\end{tabular}\n";
    rd << "\\bottomrule\\end{tabular}\n";
    std::ofstream vt(fs::path(args.out) / "variants.tex");
    if (!full) vt << "Not run at this tier: \\texttt{make verify-full} runs the " << variants.size() << " variants of \\texttt{checks.toml}.\n";
    if (full && !variants.empty()) {  // the open choices and the air, at each angle's default rung
      vt << "\\begin{tabular}{llrrrr}\\toprule\n$\\beta$ & variant & $C_{p,\\max}$ & vs sim. & $F/\\rho V^3t$ & spread \\\\\\midrule\n";
      for (std::size_t k = 0; k < angles.size(); ++k) {
        const Angle& a = angles[k];
        const double ref = sph::exact::similarity_row(a.beta_deg).cp_max;
        const Measures m0 = run_and_measure(a, a.dx_default, {}, "", st);
        vt << fmt(a.beta_deg) << "$^\\circ$ & case file & " << fmt(m0.cp_max, 4) << " & " << pct(rel(m0.cp_max, ref)) << " & "
           << fmt(m0.force, 4) << " & " << pct(m0.cp_spread) << " \\\\\n";
        for (const Variant& v : variants) {
          const Measures m = run_and_measure(a, a.dx_default, v.set, "_" + v.name, st);
          vt << " & \\texttt{" << sph::harness::latex_escape(v.name) << "} & " << fmt(m.cp_max, 4) << " & " << pct(rel(m.cp_max, ref)) << " & "
             << fmt(m.force, 4) << " (" << pct(rel(m.force, m0.force)) << ") & " << pct(m.cp_spread) << " \\\\\n";
          std::cout << "wedge_entry: " << a.beta_deg << " deg, variant " << v.name << ": Cp_max " << m.cp_max << " (case file " << m0.cp_max
                    << "), F " << m.force << " (" << m0.force << ")" << std::endl;
          if (v.name == "air") {
            const double bound = top.real("air_rel_change", std::nullopt, 0, 1);
            log.at_most(fmt(a.beta_deg) + " deg, dx = " + fmt(a.dx_default) + " m: |change of Cp_max| with air, relative", std::fabs(rel(m.cp_max, m0.cp_max)),
                        bound, v.why);
            log.at_most(fmt(a.beta_deg) + " deg, dx = " + fmt(a.dx_default) + " m: |change of F/(rho V^3 t)| with air, relative", std::fabs(rel(m.force, m0.force)),
                        bound, v.why);
          }
        }
      }
      vt << "\\bottomrule\\end{tabular}\n";
    }
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "wedge_entry: " << e.what() << "\n";
    return 2;
  }
}
