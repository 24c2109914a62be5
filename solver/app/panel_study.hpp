//! \file panel_study.hpp
//! \brief The insulation-panel study (slamsph panel-study): study points, their runs, the collect step.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/study_cli.hpp"

namespace sph::app {

struct PanelPoint {
  std::string name;
  double U = 0;         //!< impact velocity at the paper's start height [m/s]
  double deadrise = 0;  //!< [deg]
  std::vector<std::string> set;  //!< extra overrides of this point
};

//! A drop-in experimental record (cases.md): compared when the file is present, "not bundled" when absent.
struct PanelData {
  std::string probe, file, why;
  double rel_tol = 0;
};

struct PanelStudy {
  std::string dir, tier, case_file, tier_why, base_point;
  toml::table toml;
  double start_height = 0;  //!< the paper's start: pivot above the water [m] (INFER)
  double start_gap = 0;     //!< this tier's start [m]
  double g = 0;             //!< |gravity| of the case [m/s^2]
  double after_contact = 0; //!< fall past the contact at which each run ends (after_contact_fall) [m]
  double noise_width = 0;   //!< box width of the noise measure [s]
  std::vector<double> field_times;  //!< paper-clock instants of the field pictures [s]
  std::vector<std::string> tier_set, probes;
  std::vector<PanelPoint> points;
  std::vector<PanelData> data;

  double start_velocity(const PanelPoint& p) const;
  double skipped_time(const PanelPoint& p) const;
  double expected_contact(const PanelPoint& p) const;  //!< gravity-only contact time, paper clock [s]
  std::vector<std::string> overrides(const PanelPoint& p) const;
  std::filesystem::path run_dir(const std::string& out, const PanelPoint& p) const;
};

PanelStudy read_panel_study(const std::string& dir, const std::string& tier);
void run_panel_point(const PanelStudy& s, const PanelPoint& p, const std::string& out, const StudyCli& cli);
//! Measures every point, writes the tables and figures' data, records the checks; 1 when one failed.
int collect_panel_study(const PanelStudy& s, const std::string& out);

}  // namespace sph::app
