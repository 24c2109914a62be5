//! \file panel_study.hpp
//! \brief The insulation-panel study (slamsph panel-study): study points, their runs, the collect step.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "app/study_cli.hpp"
#include "app/validate_data.hpp"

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

//! The resolution ladder (study.toml [ladder]): one point run at several spacings from one start, to see
//! which measures converge (slamsph panel-study --ladder / --rung DX; folders OUT/<point>_dx<mm>mm).
struct PanelLadder {
  std::string point, why;
  std::vector<double> dx;  //!< spacings [m], coarse to fine
  double start_gap = 0;    //!< every rung's start [m]
  double settled_rel = 0;  //!< a measure has settled when its two finest rungs differ by at most this fraction
  //! The tier whose run of `point` is measured beside the finest rung (the same spacing, that tier's start): what
  //! the start alone changes; "" for none (study.toml ladder.start_tier).
  std::string start_tier;
};

//! One alternative to a choice the specification leaves open (study.toml [[choices.variant]]): the choices' point at
//! their tier with `set` added (docs/method/choices.md; slamsph panel-study --choice NAME, folder OUT/<point>_<tier>_<name>).
struct PanelVariant {
  std::string name, why;
  std::vector<std::string> set;
};

//! The sensitivity to the open choices (study.toml [choices]): one point at one tier, once as the case file has it
//! and once per variant, each measured as the study points are; a measure that a variant moves by more than
//! moved_rel is not determined by the paper's specification of the method.
struct PanelChoices {
  std::string point, tier, why;
  double moved_rel = 0;
  std::vector<PanelVariant> variants;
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
  bool has_ladder = false;
  PanelLadder ladder;
  bool has_choices = false;
  PanelChoices choices;

  double start_velocity(const PanelPoint& p) const;
  double skipped_time(const PanelPoint& p) const;
  double expected_contact(const PanelPoint& p) const;  //!< gravity-only contact time, paper clock [s]
  std::vector<std::string> overrides(const PanelPoint& p) const;
  std::filesystem::path run_dir(const std::string& out, const PanelPoint& p) const;
};

//! What the collect measures of one completed run; paper clock [s], [m/s].
struct PointResult {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  //! the pulse measures (peak, impulse, rise, FWHM) of every probe run from this long before first contact [s]
  static constexpr double kPulseLead = 1e-3;
  bool ok = false;
  std::string status;
  double t_contact = kNaN, t_right_dent = kNaN, t_left_corner = kNaN, v_contact = kNaN;
  std::map<std::string, validate::Pulse> pulse;  //!< per probe
  std::map<std::string, double> noise;           //!< per probe, RMS of the fast content [Pa]
  std::map<std::string, double> peak_box;        //!< per probe, peak of the box average over noise_width [Pa]
  std::map<std::string, double> gap;             //!< per probe, time without data in the pulse window [s] (validate::gap_time)
  //! trapped-air region: largest air area after the right dent closes it [m^2/m], largest mean air pressure [Pa]
  double V_max = kNaN, p_bubble_max = kNaN;
};

//! The air in the region between the dents at one snapshot (run clock [s], area [m^2 per metre], mean pressure [Pa]).
struct AirSample {
  double t = 0, area = 0, p_mean = 0;
  long n = 0;  //!< air particles in the region
};
//! The file of a run folder that holds its AirSample rows when its snapshots are not there (a restored record).
inline constexpr const char* kAirRegionFile = "air_region.dat";

PanelStudy read_panel_study(const std::string& dir, const std::string& tier);
void run_panel_point(const PanelStudy& s, const PanelPoint& p, const std::string& out, const StudyCli& cli);
PointResult measure_panel_point(const PanelStudy& s, const PanelPoint& p, const std::filesystem::path& dir,
                                const std::filesystem::path& out_dir, const std::string& tag, std::ostream& peaks, bool fields);
//! The study of one ladder rung: the ladder's point alone, at spacing dx, from the ladder's start; tier "dx<mm>mm".
PanelStudy rung_study(const PanelStudy& s, double dx);
//! The study of one variant of the open choices: s read at choices.tier, the choices' point alone with the variant's
//! settings added; tier "<choices.tier>_<variant>" (its folder OUT/<point>_<tier>_<variant>).
PanelStudy variant_study(const PanelStudy& s, const PanelVariant& v);
//! Reads study.toml [choices] (`ct`) into s.choices (its point among s.points, its tier among s's tiers); sets has_choices.
void read_panel_choices(const toml::table& ct, PanelStudy& s);
//! Measures the choices' point at its tier and every variant run so far into OUT/choices (choices.dat, choices.tex,
//! choices_info.tex, series and bubble files), records its checks; 1 when one failed.
int collect_panel_choices(const PanelStudy& s, const std::string& out);

//! One measure of a run that the ladder and the choices tabulate and check (a time is shown, not checked).
struct PanelMeasure {
  std::string col, label, tex, unit;  //!< col: the column name in the .dat files
  double scale;                       //!< value * scale in the tables
  std::function<double(const PointResult&)> get;
};
//! Every probe's peak, the first probe's box-average peak and impulse, the largest trapped air area and pressure, and
//! the time of the first probe's peak.
std::vector<PanelMeasure> panel_measures(const PanelStudy& s);

//! Measures the ladder's rungs run so far into OUT/ladder (ladder.dat, ladder.tex, series and bubble files),
//! records its checks; 1 when one failed.
int collect_panel_ladder(const PanelStudy& s, const std::string& out);
//! The LaTeX note under a peak table: the probes with a gap in their pulse window ("where time", e.g. "U5.5_d4 P1 0.12~ms";
//! `where` already LaTeX), and what the measures do with a gap.
std::string gap_note(const std::vector<std::string>& gaps);
//! The header of a peaks.dat (one row per `row` and probe: the columns measure_panel_point writes), for `what` (the
//! study and its selection).
void write_peaks_header(std::ostream& peaks, const PanelStudy& s, const std::string& what, const std::string& row);
//! Writes the AirSample rows of point p's run folder `dir` (from its snapshots) into `file`, self-described, at full precision.
void write_air_region(const PanelStudy& s, const PanelPoint& p, const std::filesystem::path& dir, const std::filesystem::path& file);
//! The file name of the k-th field picture's data (k: index of study.toml field_times): field_<k>.dat.
std::string panel_field_file(std::size_t k);
//! Writes field_<k>.dat into out_dir for each of s.field_times: the particles and dummies inside the picture's window
//! (in its header) of the snapshot of run folder `dir` nearest that paper instant; where `dir` has no snapshots (a
//! record or a run restored from one), copies the ones it kept. The number of files written or copied.
int write_panel_fields(const PanelStudy& s, const PanelPoint& p, const std::filesystem::path& dir, const std::filesystem::path& out_dir);
//! `panel-study --record`: copies every completed run of the current configuration and solver code (the tier's points, or
//! with `ladder` the rungs) from OUT into DIR/records/<folder>/ without its snapshots (run.json, the resolved
//! configuration, points, bodies, probes and air_region.dat); 0, or 1 when a run could not be recorded.
int record_panel_runs(const PanelStudy& s, const std::string& out, bool ladder);
//! `panel-study --restore`: copies every record of DIR/records made with this configuration and solver code into OUT,
//! where OUT holds no run of that folder yet; says what it restored and what not, and why. 0.
int restore_panel_runs(const PanelStudy& s, const std::string& out, bool ladder);
//! Measures every point, writes the tables and figures' data, records the checks; 1 when one failed.
int collect_panel_study(const PanelStudy& s, const std::string& out);

}  // namespace sph::app
