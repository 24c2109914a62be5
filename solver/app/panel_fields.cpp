//! \file panel_fields.cpp
//! \brief The field pictures of a panel study: the particles (position, pressure, phase) and dummies near the panel at
//! the paper's instants (study.toml `field_times`), from the snapshot nearest each instant, as field_<k>.dat (drawn by
//! reports/gnuplot/panel_common.gp); --record keeps them, so that a restored run (no snapshots) has its pictures. Only
//! the picture's window is written (small enough for a record), and the window travels in the file's header, so the
//! script that draws it need not know the panel.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "app/panel_study.hpp"
#include "app/validate_data.hpp"
#include "core/error.hpp"
#include "run/case_spec.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;

//! The picture's window [m] around the panel's named points at t = 0 (the panel falls vertically through it, guided):
//! from kSide left of the left corner to kSide right of the right corner, from kBelow under the undisturbed water
//! level to kAbove over it (the panel is at the water at every paper instant; the paper tier starts it 104 mm up).
constexpr double kSide = 0.08, kBelow = 0.13, kAbove = 0.14;

}  // namespace

std::string panel_field_file(std::size_t k) { return "field_" + std::to_string(k) + ".dat"; }

int write_panel_fields(const PanelStudy& s, const PanelPoint& p, const fs::path& dir, const fs::path& out_dir) {
  const auto files = validate::snapshot_files(dir.string());
  if (files.empty()) {  // a record, or a run restored from one: its own field files, if it kept them
    int n = 0;
    for (std::size_t k = 0; k < s.field_times.size(); ++k) {
      if (!fs::exists(dir / panel_field_file(k))) continue;
      std::error_code ec;
      fs::copy_file(dir / panel_field_file(k), out_dir / panel_field_file(k), fs::copy_options::overwrite_existing, ec);
      if (ec) throw InputError("panel-study: cannot copy " + (dir / panel_field_file(k)).string() + ": " + ec.message());
      ++n;
    }
    return n;
  }
  const auto pts = validate::read_points((dir / "points.csv").string());
  for (const char* name : {"left_corner", "right_corner", "water_level"})
    if (!pts.count(name)) throw InputError("panel-study: " + (dir / "points.csv").string() + " has no point '" + name + "'");
  const double x0 = pts.at("left_corner").first - kSide, x1 = pts.at("right_corner").first + kSide;
  const double y0 = pts.at("water_level").second - kBelow, y1 = pts.at("water_level").second + kAbove;
  const auto inside = [&](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
  const double t_skip = s.skipped_time(p);
  const std::string id = run::load_case(s.case_file, s.overrides(p)).id;
  for (std::size_t k = 0; k < s.field_times.size(); ++k) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < files.size(); ++i)
      if (std::fabs(files[i].first + t_skip - s.field_times[k]) < std::fabs(files[best].first + t_skip - s.field_times[k])) best = i;
    const validate::Snapshot snap = validate::read_snapshot(files[best].second, files[best].first);
    const fs::path file = out_dir / panel_field_file(k);
    std::ofstream fo(file);
    fo << "# panel-study " << id << " point " << p.name << " (" << dir.filename().string() << "): particles at t_paper = "
       << files[best].first + t_skip << " s (asked " << s.field_times[k] << " s), git " << kGitSha << "\n# window [m]: x "
       << x0 << " " << x1 << " y " << y0 << " " << y1
       << "\n# x[m] y[m] (to 10 um) p[Pa] (to 1 Pa) phase(0 water, 1 air, 2 dummy)\n" << std::fixed << std::setprecision(5);
    for (std::size_t i = 0; i < snap.phase.size(); ++i)
      if (inside(snap.x[3 * i], snap.x[3 * i + 1]))
        fo << snap.x[3 * i] << " " << snap.x[3 * i + 1] << " " << std::lround(snap.p[i]) << " " << std::lround(snap.phase[i]) << "\n";
    for (std::size_t i = 0; i < snap.wall_x.size() / 3; ++i)
      if (inside(snap.wall_x[3 * i], snap.wall_x[3 * i + 1])) fo << snap.wall_x[3 * i] << " " << snap.wall_x[3 * i + 1] << " nan 2\n";
    if (!fo) throw InputError("panel-study: cannot write " + file.string());
  }
  return static_cast<int>(s.field_times.size());
}

}  // namespace sph::app
