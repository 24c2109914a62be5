//! \file run_summary.cpp
//! \brief summary.json of a run (see run_summary.hpp).
#include "app/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/validate_data.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;

std::string js(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

}  // namespace

void write_run_summary(const std::string& out_dir) {
  const fs::path out(out_dir);
  struct Signal {
    std::string name, unit;
    validate::Curve c;
  };
  std::vector<Signal> signals;
  double t0 = NAN;
  if (fs::exists(out / "probes.csv")) {
    const validate::Table t = validate::read_table((out / "probes.csv").string());
    for (std::size_t k = 1; k < t.names.size(); ++k) {
      Signal s{t.names[k], "Pa", {}};
      for (const auto& r : t.rows) s.c.x.push_back(r[0]), s.c.y.push_back(r[k]);
      signals.push_back(s);
    }
  }
  if (fs::exists(out / "bodies.csv")) {
    const validate::Table t = validate::read_table((out / "bodies.csv").string());
    const bool three_d = std::any_of(t.names.begin(), t.names.end(), [](const std::string& n) { return n.rfind("z_c", 0) == 0; });
    const std::size_t c_y = t.col(three_d ? "z_c" : "y_c");  // the vertical: the last axis
    // the first body's rows: bodies.csv interleaves one row per body and sample
    const auto pts = fs::exists(out / "points.csv") ? validate::read_points((out / "points.csv").string(), three_d)
                                                    : std::map<std::string, std::pair<double, double>>{};
    const double y_low = pts.count("lowest") ? pts.at("lowest").second : NAN;  // (x, vertical)
    const double y_water = pts.count("water_level") ? pts.at("water_level").second : NAN;
    std::vector<std::size_t> first;
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      if (i == 0 || t.rows[i][0] != t.rows[i - 1][0]) first.push_back(i);
    if (std::isfinite(y_low) && std::isfinite(y_water) && !first.empty()) {
      const double y_c0 = t.rows[first[0]][c_y];  // first sample (after the first step): offsets lag by one step's motion
      for (std::size_t j = 1; j < first.size() && std::isnan(t0); ++j) {
        const double a = t.rows[first[j - 1]][c_y] - y_c0 + y_low - y_water, b = t.rows[first[j]][c_y] - y_c0 + y_low - y_water;
        if (a > 0 && b <= 0) t0 = t.rows[first[j - 1]][0] + (t.rows[first[j]][0] - t.rows[first[j - 1]][0]) * a / (a - b);
      }
    }
    const std::vector<const char*> cols = three_d ? std::vector<const char*>{"F_x", "F_y", "F_z", "T_x", "T_y", "T_z"}
                                                  : std::vector<const char*>{"F_x", "F_y[N/m]", "torque", "F_y_total"};
    for (const char* col : cols) {
      const std::size_t c = t.col(col);
      Signal s{t.names[c], "", {}};
      for (std::size_t i : first) s.c.x.push_back(t.rows[i][0]), s.c.y.push_back(t.rows[i][c]);
      signals.push_back(s);
    }
  }
  std::ofstream o(out / "summary.json.tmp");
  o << "{\n  \"git\": \"" << kGitSha << "\",\n  \"about\": \"per signal: peak, time of peak (raw and t - t0), impulse (trapezoid, no data = 0), "
       "10-90 % rise time, width at half maximum; t0 = the instant the builder's point 'lowest' of the first body reaches "
       "'water_level' (null when the case has none); only the first body's signals\",\n  \"t0\": " << js(t0) << ",\n  \"signals\": {";
  for (std::size_t k = 0; k < signals.size(); ++k) {
    const validate::Pulse p = validate::pulse(signals[k].c, {-1e300, 1e300});
    o << (k ? "," : "") << "\n    \"" << signals[k].name << "\": {\"peak\": " << js(p.peak) << ", \"t_peak\": " << js(p.x_peak)
      << ", \"t_peak_minus_t0\": " << js(p.x_peak - t0) << ", \"impulse\": " << js(p.impulse) << ", \"rise_10_90\": " << js(p.rise)
      << ", \"fwhm\": " << js(p.fwhm) << "}";
  }
  o << "\n  }\n}\n";
  o.close();
  fs::rename(out / "summary.json.tmp", out / "summary.json");
}

}  // namespace sph::app
