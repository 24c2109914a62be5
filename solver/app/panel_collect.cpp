//! \file panel_collect.cpp
//! \brief `slamsph panel-study ... --collect`: measures every point of an insulation-panel study and evaluates its
//! checks (study.toml [checks.*], each with its tolerance and reason). Per point, on the paper's clock: the kinematic
//! events (lowest point, right dent, left corner at the undisturbed water level), per probe the pulse (peak, time,
//! impulse, 10-90 % rise, FWHM) and its noise, the trapped air between the dents (volume, mean pressure). Writes OUT/
//! peaks.dat, events.dat, bubble_<point>.dat, series_<point>.dat, field_<k>.dat, peaks.tex, references.tex, events.tex, tier.tex.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "app/panel_study.hpp"
#include "app/validate_data.hpp"
#include "cases/polygon_2d.hpp"
#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/latex.hpp"
#include "io/table_reader.hpp"
#include "run/case_spec.hpp"
#include "run/runner.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;
using validate::Curve;
using validate::Pulse;
using validate::Table;

constexpr double kNaN = PointResult::kNaN;


std::map<std::string, Vec<2>> read_points(const fs::path& file) {
  std::map<std::string, Vec<2>> out;
  for (const auto& [name, xy] : validate::read_points(file.string())) out[name] = Vec<2>(xy.first, xy.second);
  return out;
}

//! Body displacement (rigid, 2D) from bodies.csv: x(t) = x_c(t) + R(theta(t) - theta0) (x0 - x_c0).
struct Trajectory {
  std::vector<double> t, xc, yc, th, vy;
  //! Position at sample k of the body point that was at x0 at the first sample.
  Vec<2> at_sample(std::size_t k, const Vec<2>& x0) const {
    const Vec<2> c0(xc.front(), yc.front());
    return Vec<2>(xc[k], yc[k]) + cases::rotate_about(x0, c0, th[k] - th.front()) - c0;
  }
  //! The same at time tq (the last sample at or before it).
  Vec<2> at(double tq, const Vec<2>& x0) const {
    const auto it = std::upper_bound(t.begin(), t.end(), tq);
    return at_sample(it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1, x0);
  }
};

//! First time (linear between samples) the point x0 of the body reaches height y_s, moving down; t_shift added.
double crossing_time(const Trajectory& tr, const Vec<2>& x0, double y_s, double t_shift) {
  for (std::size_t k = 1; k < tr.t.size(); ++k) {
    const double a = tr.at_sample(k - 1, x0)[1] - y_s, b = tr.at_sample(k, x0)[1] - y_s;
    if (a > 0 && b <= 0) return t_shift + tr.t[k - 1] + (tr.t[k] - tr.t[k - 1]) * a / (a - b);
  }
  return kNaN;
}

//! A run's body trajectory from its bodies.csv, with the t = 0 sample of points.csv prepended.
Trajectory read_trajectory(const fs::path& dir) {
  const Table bodies = validate::read_table((dir / "bodies.csv").string());
  Trajectory tr;
  for (const auto& row : bodies.rows) {
    tr.t.push_back(row[bodies.col("t")]);
    tr.xc.push_back(row[bodies.col("x_c")]);
    tr.yc.push_back(row[bodies.col("y_c")]);
    tr.th.push_back(row[bodies.col("theta")]);
    tr.vy.push_back(row[bodies.col("v_c")]);
  }
  if (!tr.t.empty() && tr.t.front() > 0.0) {  // points.csv holds t = 0, bodies.csv starts after the first step
    const auto& row0 = bodies.rows.front();
    const double t1 = tr.t.front();
    tr.t.insert(tr.t.begin(), 0.0);
    tr.xc.insert(tr.xc.begin(), tr.xc.front() - t1 * row0[bodies.col("u_c")]);
    tr.yc.insert(tr.yc.begin(), tr.yc.front() - t1 * tr.vy.front());
    tr.th.insert(tr.th.begin(), tr.th.front() - t1 * row0[bodies.col("omega")]);
    tr.vy.insert(tr.vy.begin(), tr.vy.front());
  }
  return tr;
}

//! The air in the quadrilateral bubble_0..3 (moving with the panel) at every snapshot of `dir` (run clock); without
//! snapshots (a run restored from its record) the rows of dir/air_region.dat, which --record wrote from them.
std::vector<AirSample> air_region(const run::CaseSpec& spec, const fs::path& dir, const std::map<std::string, Vec<2>>& pts,
                                  const Trajectory& tr) {
  std::vector<AirSample> out;
  const auto files = validate::snapshot_files(dir.string());
  if (files.empty()) {
    if (!fs::exists(dir / kAirRegionFile)) return out;
    const Table t = validate::read_table((dir / kAirRegionFile).string());
    for (const auto& row : t.rows)
      out.push_back({row[t.col("t")], row[t.col("air_area")], row[t.col("mean_air_p")], static_cast<long>(row[t.col("n_air")])});
    return out;
  }
  const double rho0_air = spec.phases.size() > 1 ? spec.phases[1].rho0 : kNaN, dx = spec.run.dx;
  for (const auto& [t, path] : files) {
    cases::Polygon2 quad;
    for (int k = 0; k < 4; ++k) quad.v.push_back(tr.at(t, pts.at("bubble_" + std::to_string(k))));
    const validate::Snapshot snap = validate::read_snapshot(path, t);
    AirSample a{t, 0.0, kNaN, 0};
    double ps = 0;
    for (std::size_t i = 0; i < snap.phase.size(); ++i) {
      if (static_cast<int>(snap.phase[i]) != 1 || !quad.inside(Vec<2>(snap.x[3 * i], snap.x[3 * i + 1]))) continue;
      a.area += rho0_air * dx * dx / snap.rho[i];
      ps += snap.p[i];
      ++a.n;
    }
    if (a.n > 0) a.p_mean = ps / a.n;
    out.push_back(a);
  }
  return out;
}

std::string f3(double v) { return harness::fmt(v, 3); }
std::string f4(double v) { return harness::fmt(v, 4); }

}  // namespace

void write_air_region(const PanelStudy& s, const PanelPoint& p, const fs::path& dir, const fs::path& file) {
  const run::CaseSpec spec = run::load_case(s.case_file, s.overrides(p));
  const auto pts = read_points(dir / "points.csv");
  std::ofstream f(file);
  f << "# slamsph panel-study " << spec.id << " point " << p.name << " (" << dir.filename().string() << "): air in the region between"
       " the dents below the face (bubble_0..3 of points.csv, moving with the panel) at every snapshot, written by --record from"
       " the snapshots of the run (git " << kGitSha << ")\n# area = sum rho0_air dx^2 / rho [m^2 per metre]; t on the run clock\n"
       "t[s],air_area[m^2],mean_air_p[Pa],n_air\n";
  f.precision(17);
  if (pts.count("bubble_0"))
    for (const AirSample& a : air_region(spec, dir, pts, read_trajectory(dir))) f << a.t << "," << a.area << "," << a.p_mean << "," << a.n << "\n";
  if (!f) throw InputError("panel-study --record: cannot write " + file.string());
}

void write_peaks_header(std::ostream& peaks, const PanelStudy& s, const std::string& what, const std::string& row) {
  peaks << "# slamsph panel-study " << what << ", git " << kGitSha
        << "\n# per " << row << " and probe: peak p [Pa], its time (paper clock) [s], impulse [Pa s], 10-90 % rise [s], FWHM [s], noise [Pa]"
           " (RMS of p minus its box average over " << s.noise_width << " s, after first contact),"
           " peak of that box average [Pa] (a single sample's peak at one probe is sensitive: this one less so),"
           " time without data (fluid kernel sum below numerics.probe_min_kernel_sum) in the pulse window [s]; a gap up to the"
           " box width long is bridged linearly in the impulse, noise and box average, a longer one read as zero gauge\n"
        << "# " << row << " probe peak t_peak impulse rise fwhm noise peak_box gap\n";
}

//! Measures the run folder `dir` of point p of study s (its tier's overrides): events, probe pulses, the trapped
//! air; writes series_<tag>.dat and bubble_<tag>.dat into out_dir, a row per probe into `peaks`, and (fields) the
//! field pictures. r.ok is false (nothing measured) unless the run completed with the current
//! configuration.
PointResult measure_panel_point(const PanelStudy& s, const PanelPoint& p, const fs::path& dir, const fs::path& out_dir,
                                const std::string& tag, std::ostream& peaks, bool fields) {
  PointResult r;
  const run::CaseSpec spec = run::load_case(s.case_file, s.overrides(p));
  r.status = run::cached_run_status(dir.string(), io::fnv1a_hex(run::resolved_text(spec)));
  if (r.status != "completed") return r;  // (not used: a folder of another configuration is not listed as reused)
  validate::mark_used(dir.string());
  r.ok = true;
  const double t_skip = s.skipped_time(p);
  const double y_s = validate::builder_points(spec).at("water_level").at(1);  // the still water on the lattice
  const auto pts = read_points(dir / "points.csv");
  const Trajectory tr = read_trajectory(dir);
  r.t_contact = crossing_time(tr, pts.at("lowest"), y_s, t_skip);
  if (pts.count("bubble_2")) r.t_right_dent = crossing_time(tr, pts.at("bubble_2"), y_s, t_skip);
  r.t_left_corner = crossing_time(tr, pts.at("left_corner"), y_s, t_skip);
  for (std::size_t k = 0; k + 1 < tr.t.size(); ++k)
    if (tr.t[k] + t_skip <= r.t_contact) r.v_contact = -tr.vy[k];
  // probes on the paper clock
  const std::string probes_csv = (dir / "probes.csv").string();
  std::ofstream ser(out_dir / ("series_" + tag + ".dat"));
  ser << "# panel-study " << spec.id << " point " << p.name << ": probe pressures [Pa] on the paper clock (t_run + " << t_skip
      << " s), nan = dry, git " << kGitSha << "\n# t[s]";
  std::vector<Curve> curves;
  for (const auto& name : s.probes) {
    Curve c = validate::read_probe(probes_csv, name);
    for (auto& x : c.x) x += t_skip;
    const validate::Window w{r.t_contact - PointResult::kPulseLead, 1e300};  // opens kPulseLead before first contact
    // a gap (the kernel sum of both phases below numerics.probe_min_kernel_sum) is a hole in the two-phase fluid, not the
    // atmosphere: the integral measures bridge one no longer than the box width (below the resolution the signals are
    // compared at), a longer one stays zero gauge; both are reported; the rise and width stay undetermined across a gap
    double peak_box = kNaN, t_box;
    r.pulse[name] = Pulse{kNaN, kNaN, kNaN, kNaN, kNaN};  // no contact, no pulse window: nothing measured
    r.noise[name] = r.gap[name] = kNaN;
    if (!std::isnan(r.t_contact)) {
      const Curve bridged = validate::bridge_gaps(c, s.noise_width);
      r.pulse[name] = validate::pulse(c, w);
      r.pulse[name].impulse = validate::impulse(bridged, w);
      r.noise[name] = validate::noise_rms(bridged, r.t_contact, s.noise_width);
      r.gap[name] = validate::gap_time(c, w.lo);
      validate::peak(validate::box_average(bridged, s.noise_width), w, peak_box, t_box);
    }
    r.peak_box[name] = peak_box;
    peaks << tag << " " << name << " " << r.pulse[name].peak << " " << r.pulse[name].x_peak << " " << r.pulse[name].impulse << " "
          << r.pulse[name].rise << " " << r.pulse[name].fwhm << " " << r.noise[name] << " " << peak_box << " " << r.gap[name] << "\n";
    curves.push_back(c);
    ser << " p_" << name << "[Pa]";
  }
  ser << "\n";
  for (std::size_t i = 0; !curves.empty() && i < curves[0].x.size(); ++i) {
    ser << curves[0].x[i];
    for (const auto& c : curves) ser << " " << c.y[i];
    ser << "\n";
  }
  // trapped air between the dents: from the snapshots, or from air_region.dat where a restored record has none
  std::ofstream bub(out_dir / ("bubble_" + tag + ".dat"));
  bub << "# panel-study " << spec.id << " point " << p.name << ": air in the region between the dents below the face (moves with the"
         " panel), from the snapshots; area = sum rho0_air dx^2 / rho [m^2 per metre], git " << kGitSha
      << "\n# t_paper[s] air_area[m^2] mean_air_p[Pa] n_air\n";
  if (pts.count("bubble_0")) {
    const double t_close = std::isnan(r.t_right_dent) ? 1e9 : r.t_right_dent;
    for (const AirSample& a : air_region(spec, dir, pts, tr)) {
      const double tp = a.t + t_skip;
      bub << tp << " " << a.area << " " << a.p_mean << " " << a.n << "\n";
      if (tp >= t_close && a.n > 0) {
        if (std::isnan(r.V_max) || a.area > r.V_max) r.V_max = a.area;
        if (std::isnan(r.p_bubble_max) || a.p_mean > r.p_bubble_max) r.p_bubble_max = a.p_mean;
      }
    }
    // field pictures of the base point at the paper's instants (nearest snapshot, or a record's own)
    if (fields) {
      std::error_code ec;
      for (std::size_t k = 0; k < s.field_times.size(); ++k)  // none stale from an earlier collect
        for (const char* ext : {".dat", ".pdf"}) fs::remove((out_dir / panel_field_file(k)).replace_extension(ext), ec);
      write_panel_fields(s, p, dir, out_dir);
    }
  }
  return r;
}

std::string gap_note(const std::vector<std::string>& gaps) {
  if (gaps.empty()) return "No probe lacks data (fluid kernel sum below \\texttt{numerics.probe\\_min\\_kernel\\_sum}) in its pulse window.";
  std::string list;
  for (const auto& g : gaps) list += (list.empty() ? "" : "; ") + g;
  return "Without data in the pulse window (the fluid kernel sum below \\texttt{numerics.probe\\_min\\_kernel\\_sum}: little or no fluid "
         "of either phase within reach, bridged linearly in the impulse, noise and box average when at most the box width long, read as "
         "zero gauge when longer; rise and FWHM undetermined across it): " + list + ".";
}

int collect_panel_study(const PanelStudy& s, const std::string& out) {
  const run::CaseSpec base = run::load_case(s.case_file, {});
  harness::CheckLog log(base.id);
  const toml::table empty;
  const toml::table& checks = s.toml["checks"].as_table() ? *s.toml["checks"].as_table() : empty;
  std::map<std::string, PointResult> res;
  std::ofstream events(fs::path(out) / "events.dat"), peaks(fs::path(out) / "peaks.dat");
  events << "# slamsph panel-study " << base.id << ", tier " << s.tier << ", git " << kGitSha
         << "\n# paper clock [s]: first contact (lowest point at the water level), right dent tip, left corner; v at contact [m/s];"
            " trapped-air region: largest air area [m^2/m] and mean air pressure [Pa]\n"
         << "# point U[m/s] deadrise[deg] t_contact t_right_dent t_left_corner v_contact V_bubble_max p_bubble_max\n";
  write_peaks_header(peaks, s, base.id + ", tier " + s.tier, "point");
  for (const PanelPoint& p : s.points) {
    const fs::path dir = s.run_dir(out, p);
    const PointResult r = measure_panel_point(s, p, dir, out, p.name, peaks, p.name == s.base_point);
    log.precondition(p.name + ": run completed", r.status == "completed",
              "every study point must have run to completion with the current configuration (run.json in " + dir.string() + ": " +
                  (r.status.empty() ? std::string("none") : r.status) + ")");
    events << p.name << " " << p.U << " " << p.deadrise << " " << r.t_contact << " " << r.t_right_dent << " " << r.t_left_corner << " "
           << r.v_contact << " " << r.V_max << " " << r.p_bubble_max << "\n";
    res[p.name] = r;
  }
  std::size_t n_ok = 0;
  for (const auto& [name, r] : res) n_ok += r.ok ? 1 : 0;
  // (scripts/validate reads this line: a collect apart with no point measured is left out of the report)
  std::cout << "panel-study " << base.id << ": " << n_ok << " of " << res.size()
            << " points measured (the others not run to completion with the current configuration)\n";

  // ---- checks (study.toml [checks.*]) ----
  io::TableReader ck(checks, "checks");
  auto sub = [&](const std::string& name) -> const toml::table* { return ck.table(name, false); };
  auto peak_of = [&](const std::string& pt, const std::string& probe) {
    auto it = res.find(pt);
    if (it == res.end()) throw InputError("study.toml [checks]: point \"" + pt + "\" is not a [[point]]");
    if (!it->second.ok) return kNaN;
    auto jt = it->second.pulse.find(probe);
    if (jt == it->second.pulse.end()) throw InputError("study.toml [checks]: probe \"" + probe + "\" is not in study.probes");
    return jt->second.peak;
  };
  struct ReferencePeak {
    std::string point, probe;
    double p;  // [Pa]
  };
  std::vector<ReferencePeak> references;  // the [[checks.peak]] references, for references.tex
  for (const toml::table* t : ck.tables("peak")) {
    io::TableReader r(*t, "checks.peak");
    const std::string pt = r.string("point", std::nullopt), probe = r.string("probe", std::nullopt);
    const double ref = r.real("reference", std::nullopt, 0.0, 1e12, true), tol = r.real("rel_tol", std::nullopt, 0.0, 10.0, true);
    const std::string why = r.string("why", std::nullopt);
    r.finish();
    log.near_rel(pt + ": " + probe + " peak [Pa]", peak_of(pt, probe), ref, tol, why);
    references.push_back({pt, probe, ref});
  }
  for (const toml::table* t : ck.tables("event")) {
    io::TableReader r(*t, "checks.event");
    const std::string pt = r.string("point", std::nullopt), what = r.choice("event", std::nullopt, {"contact", "right_dent", "left_corner", "peak"});
    const std::string probe = what == "peak" ? r.string("probe", std::nullopt) : std::string();
    const double ref = r.real("reference", std::nullopt, 0.0, 10.0), tol = r.real("abs_tol", std::nullopt, 0.0, 1.0, true);
    const std::string why = r.string("why", std::nullopt);
    r.finish();
    const PointResult& q = res.at(pt);
    const double v = what == "contact" ? q.t_contact : what == "right_dent" ? q.t_right_dent : what == "left_corner" ? q.t_left_corner
                     : (q.ok ? q.pulse.at(probe).x_peak : kNaN);
    log.near(pt + ": time of " + (what == "peak" ? probe + " peak" : what) + " [s]", v, ref, tol, why);
  }
  if (const toml::table* t = sub("largest")) {  // one probe has the largest peak of a point
    io::TableReader r(*t, "checks.largest");
    const std::string pt = r.string("point", std::nullopt), probe = r.string("probe", std::nullopt), why = r.string("why", std::nullopt);
    r.finish();
    double other = 0;
    int n_other = 0;
    for (const auto& name : s.probes)
      if (name != probe) other = std::max(other, peak_of(pt, name)), ++n_other;
    if (n_other == 0) throw InputError("checks.largest: study.probes holds no probe other than \"" + probe + "\"");
    log.at_least(pt + ": " + probe + " peak / largest other probe peak", peak_of(pt, probe) / other, 1.0, why);
  }
  if (const toml::table* t = sub("bubble_probes")) {  // two probes in the bubble: close peaks, smooth, much smaller than a reference
    io::TableReader r(*t, "checks.bubble_probes");
    const std::string pt = r.string("point", std::nullopt), why = r.string("why", std::nullopt);
    const std::vector<std::string> pair = r.strings("probes", {}, {});
    const std::vector<std::string> rough = r.strings("rougher", {}, {});
    const std::string ref = r.string("much_smaller_than", std::nullopt);
    const double close = r.real("close_rel", std::nullopt, 0.0, 1.0, true), smaller = r.real("max_ratio", std::nullopt, 0.0, 1.0, true);
    r.finish();
    if (pair.size() != 2 || rough.empty())
      throw InputError("checks.bubble_probes: probes must name two probes and rougher at least one");
    const double a = peak_of(pt, pair[0]), b = peak_of(pt, pair[1]);
    log.at_most(pt + ": |" + pair[0] + " - " + pair[1] + "| peak / the larger", std::fabs(a - b) / std::max(a, b), close, why);
    log.at_most(pt + ": larger of " + pair[0] + ", " + pair[1] + " peaks / " + ref + " peak", std::max(a, b) / peak_of(pt, ref), smaller, why);
    const PointResult& q = res.at(pt);
    if (q.ok) {
      double smooth = 0, rougher = 1e300;  // relative noise: noise / peak
      for (const auto& n : pair) smooth = std::max(smooth, q.noise.at(n) / q.pulse.at(n).peak);
      for (const auto& n : rough) rougher = std::min(rougher, q.noise.at(n) / q.pulse.at(n).peak);
      log.at_most(pt + ": relative noise of " + pair[0] + ", " + pair[1] + " / that of the rougher probes", smooth / rougher, 1.0, why);
    } else {
      log.holds(pt + ": relative noise of the bubble probes (run missing)", false, why);
    }
  }
  for (const toml::table* t : ck.tables("monotone")) {  // peaks increase along a list of points
    io::TableReader r(*t, "checks.monotone");
    const std::vector<std::string> pts = r.strings("points", {}, {}), probes = r.strings("probes", {}, {});
    const std::string what = r.choice("quantity", std::string("peak"), {"peak", "bubble_area"});
    const std::string label = r.string("label", std::nullopt), why = r.string("why", std::nullopt);
    r.finish();
    if (pts.size() < 2 || (what == "peak" && probes.empty()))
      throw InputError("checks.monotone \"" + label + "\": needs at least two points (and probes for quantity = \"peak\")");
    bool ok = true;
    std::string seq;
    if (what == "peak") {
      for (const auto& probe : probes) {
        seq += (seq.empty() ? "" : "; ") + probe + ":";
        for (std::size_t k = 0; k < pts.size(); ++k) {
          seq += " " + f3(peak_of(pts[k], probe) / 1e6);
          if (k > 0) ok = ok && peak_of(pts[k], probe) > peak_of(pts[k - 1], probe);
        }
      }
      seq += " MPa";
    } else {
      for (std::size_t k = 0; k < pts.size(); ++k) {
        seq += " " + f3(1e4 * res.at(pts[k]).V_max);
        if (k > 0) ok = ok && res.at(pts[k]).V_max > res.at(pts[k - 1]).V_max;
      }
      seq += " cm^2";
    }
    log.holds(label + " (" + seq + ")", ok, why);
  }
  for (const toml::table* t : ck.tables("below")) {  // peak at point a below the one at point b
    io::TableReader r(*t, "checks.below");
    const std::string a = r.string("point", std::nullopt), b = r.string("than", std::nullopt), probe = r.string("probe", std::nullopt);
    const std::string why = r.string("why", std::nullopt);
    r.finish();
    log.at_most(a + " / " + b + ": " + probe + " peak ratio", peak_of(a, probe) / peak_of(b, probe), 1.0, why);
  }
  for (const toml::table* t : ck.tables("velocity")) {  // kinematics of the start inference
    io::TableReader r(*t, "checks.velocity");
    const std::string pt = r.string("point", std::nullopt), why = r.string("why", std::nullopt);
    const double ref = r.real("reference", std::nullopt, 0.0, 100.0, true), tol = r.real("rel_tol", std::nullopt, 0.0, 1.0, true);
    r.finish();
    log.near_rel(pt + ": panel speed at first contact [m/s]", res.at(pt).v_contact, ref, tol, why);
  }

  ck.finish();
  {  // drop-in experimental data: compared when present, said to be absent otherwise (not a pass)
    std::ofstream tex(fs::path(out) / "data.tex");
    if (s.data.empty()) tex << "No experimental record is expected for this case (cases.md).\n";
    for (const PanelData& d : s.data) {
      if (!fs::exists(d.file)) {
        tex << "Probe \\texttt{" << harness::latex_escape(d.probe) << "}: \\textbf{reference data not bundled} (\\texttt{"
            << harness::latex_escape(d.file) << "} absent): no comparison with the experiment.\\par\n";
        continue;
      }
      const Curve ref = validate::read_csv(d.file);
      double ref_peak, ref_t;
      validate::peak(ref, {-1e9, 1e9}, ref_peak, ref_t);
      log.near_rel(s.base_point + ": " + d.probe + " peak vs experiment [Pa]", peak_of(s.base_point, d.probe), ref_peak, d.rel_tol, d.why);
      tex << "Probe \\texttt{" << harness::latex_escape(d.probe) << "}: compared with \\texttt{" << harness::latex_escape(d.file) << "} (peak " << f3(ref_peak / 1e6) << "~MPa).\\par\n";
    }
  }

  // ---- tables for the report ----
  const run::CaseSpec spec0 = run::load_case(s.case_file, s.overrides(s.points.front()));
  // the scale of an impact peak in a weakly compressible code: the water-hammer pressure rho0 c0 v_c of the
  // densest phase with its (artificial) sound speed, c0 being a case-file number, and v_c the panel's measured
  // speed at first contact (a point's U is its start speed: Mark-III starts at 5 m/s to meet the water at 6)
  auto water_hammer = [&](const PanelPoint& p, double v_c) {  // per point: a point's overrides could change c0
    const run::CaseSpec sp = run::load_case(s.case_file, s.overrides(p));
    const auto w = std::max_element(sp.phases.begin(), sp.phases.end(),
                                    [](const run::PhaseSpec& a, const run::PhaseSpec& b) { return a.rho0 < b.rho0; });
    return w->rho0 * w->c0 * v_c;
  };
  {
    std::ofstream tex(fs::path(out) / "peaks.tex");
    tex << "\\fitwidth{\\begin{tabular}{lrrr";
    for (std::size_t k = 0; k <= s.probes.size(); ++k) tex << "r";
    tex << "}\\toprule point & $U_0$ [m/s] & deadrise [$^\\circ$] & $v_c$ [m/s]";
    for (const auto& n : s.probes) tex << " & " << n << " [MPa]";
    tex << " & largest / $\\rho_0 c_0 v_c$\\\\\\midrule\n";
    for (const PanelPoint& p : s.points) {
      const PointResult& q = res.at(p.name);
      tex << "\\texttt{" << harness::latex_escape(p.name) << "} & " << p.U << " & " << p.deadrise << " & "
          << (q.ok && std::isfinite(q.v_contact) ? f3(q.v_contact) : std::string("--"));
      double largest = 0;
      for (const auto& n : s.probes) {
        tex << " & " << (q.ok ? f3(q.pulse.at(n).peak / 1e6) : std::string("--"));
        if (q.ok) largest = std::max(largest, q.pulse.at(n).peak);
      }
      tex << " & " << (q.ok ? f3(largest / water_hammer(p, q.v_contact)) : std::string("--")) << "\\\\\n";
    }
    tex << "\\bottomrule\\end{tabular}}\n";
    std::vector<std::string> gaps;
    for (const PanelPoint& p : s.points) {
      const PointResult& q = res.at(p.name);
      if (q.ok)
        for (const auto& n : s.probes)
          if (q.gap.at(n) > 0) gaps.push_back("\\texttt{" + harness::latex_escape(p.name) + "} " + n + " " + harness::fmt(1e3 * q.gap.at(n), 3) + "~ms");
    }
    tex << "\n\n\\medskip{\\raggedright\\footnotesize $U_0$: the point's speed at $t = 0$ (its start); $v_c$: the panel's measured "
           "speed at first contact. "
        << gap_note(gaps) << "\\par}\n";
  }
  {  // the reference peaks on the same scale, the reference's speed at contact that of the study's inferred start (U at
     // start_height) and a gravity-only fall, sqrt(U^2 + 2 g start_height): the kinematics the paper clock assumes
    std::ofstream tex(fs::path(out) / "references.tex");
    if (references.empty()) tex << "No reference peak is checked for this case.\n";
    else {
      tex << "\\begin{tabular}{llrrrr}\\toprule point & probe & reference [MPa] & reference / $\\rho_0 c_0 v_{c,\\mathrm{ref}}$ & this run [MPa] & "
             "this run / $\\rho_0 c_0 v_c$\\\\\\midrule\n";
      for (const ReferencePeak& rp : references) {
        const PanelPoint& p = *std::find_if(s.points.begin(), s.points.end(), [&](const PanelPoint& q) { return q.name == rp.point; });
        const PointResult& q = res.at(p.name);
        const double ours = peak_of(p.name, rp.probe);
        tex << "\\texttt{" << harness::latex_escape(p.name) << "} & " << harness::latex_escape(rp.probe) << " & " << f3(rp.p / 1e6) << " & "
            << f3(rp.p / water_hammer(p, std::sqrt(p.U * p.U + 2.0 * s.g * s.start_height))) << " & " << (q.ok ? f3(ours / 1e6) : std::string("--")) << " & "
            << (q.ok ? f3(ours / water_hammer(p, q.v_contact)) : std::string("--")) << "\\\\\n";
      }
      tex << "\\bottomrule\\end{tabular}\n\n\\medskip{\\raggedright\\footnotesize $v_{c,\\mathrm{ref}} = \\sqrt{U^2 + 2 g h_0}$, $h_0$ = " << harness::fmt(1e3 * s.start_height, 4)
          << "~mm: the reference's speed at contact inferred from its start (gravity only, as the paper clock assumes); "
             "$v_c$: this run's measured speed at first contact.\\par}\n";
    }
  }
  {
    std::ofstream tex(fs::path(out) / "events.tex");
    tex << "\\begin{tabular}{lrrrrrr}\\toprule point & contact [ms] & right dent [ms] & left corner [ms] & $v$ at contact [m/s] & "
           "air area max [cm$^2$] & air $p$ max [kPa]\\\\\\midrule\n";
    for (const PanelPoint& p : s.points) {
      const PointResult& q = res.at(p.name);
      tex << "\\texttt{" << harness::latex_escape(p.name) << "} & " << f4(1e3 * q.t_contact) << " & " << f4(1e3 * q.t_right_dent) << " & " << f4(1e3 * q.t_left_corner)
          << " & " << f3(q.v_contact) << " & " << f3(1e4 * q.V_max) << " & " << f3(q.p_bubble_max / 1e3) << "\\\\\n";
    }
    tex << "\\bottomrule\\end{tabular}\n";
  }
  {
    std::ofstream t(fs::path(out) / "tier.tex");
    t << "\\textbf{Tier \\texttt{" << s.tier << "}}: $\\Delta x = " << 1e3 * spec0.run.dx << "$~mm; the panel starts with its pivot "
      << 1e3 * s.start_gap << "~mm above the water (the paper: " << 1e3 * s.start_height << "~mm), moving at the speed of a gravity-only fall from "
      << "there; times are on the paper's clock. " << harness::latex_escape(s.tier_why) << "\n";
  }
  std::cout << "panel-study " << base.id << ": " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
  return log.failures() > 0 ? 1 : 0;
}

}  // namespace sph::app
