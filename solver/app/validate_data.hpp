//! \file validate_data.hpp
//! \brief Data and metrics of `slamsph validate-case`: curves (x, y) read from experimental CSV files
//! (with '#' provenance headers), from probes.csv and from the particle snapshots (surge-front
//! position = largest x of one phase + dx/2); metrics on a window [T0, T1] of the scaled time: peak,
//! time of peak, impulse (trapezoid) and the RMS difference sim - experiment at the experimental
//! abscissae (simulation interpolated with gsl_interp_linear).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sph::run {
struct CaseSpec;
}

namespace sph::app::validate {

struct Curve {
  std::vector<double> x, y;           //!< abscissa (scaled time) and value, in file order
  std::vector<std::string> header;    //!< the '#' lines of the source file (provenance)
  std::string x_name, y_name;         //!< column names
};

//! Reads a CSV file "# ..." header lines, one line of column names, then numbers (two columns used).
Curve read_csv(const std::string& path);
//! Reads column "p_<probe>[Pa]" of probes.csv: x = t [s], y = p [Pa] (nan kept: no data).
Curve read_probe(const std::string& probes_csv, const std::string& probe);

//! A CSV written by the runner or a data file: '#' comment lines, one line of column names, numeric
//! rows ("nan" = no data; a truncated last row of a killed run is skipped).
struct Table {
  std::vector<std::string> header, names;
  std::vector<std::vector<double>> rows;
  //! Index of the first column whose name starts with `prefix`; InputError when none does.
  std::size_t col(const std::string& prefix) const;
};
Table read_table(const std::string& path);
//! The builder's named points of a run (OUT/points.csv, written by the runner): name -> (x, y) [m]
//! (2D); with `vertical_last` (3D files): name -> (x, z), the last column as the vertical.
std::map<std::string, std::pair<double, double>> read_points(const std::string& path, bool vertical_last = false);
//! The builder's named points of a case at t = 0 (Scene::points) at full precision: the lattice facts (the water
//! level, a body's lowest point) as the builder placed them, built from the case itself (no run needed).
std::map<std::string, std::vector<double>> builder_points(const run::CaseSpec& spec);
//! Touches DIR/used.stamp: a validation driver used (ran or reused) this run folder now, so that the
//! report's stale-result list (scripts/validate) ignores folders no current configuration uses.
void mark_used(const std::string& dir);
//! The particle snapshots particles_*.h5 of a run: (time, path), sorted by time.
std::vector<std::pair<double, std::string>> snapshot_files(const std::string& run_dir);
//! The fields of one snapshot the analyses use: positions as x,y,z triples [m], gauge pressure [Pa],
//! density [kg/m^3], phase index; wall and body dummy positions and their pressures (Eq. 9) [Pa].
struct Snapshot {
  double t = 0;
  std::vector<double> x, p, rho, phase, wall_x, wall_p;
};
Snapshot read_snapshot(const std::string& path, double t);
//! Front position from the snapshots particles_*.h5 in `run_dir`: x = t [s], y = max x of the fluid
//! particles of phase `phase` plus dx/2 (the edge of the leading particle's volume) [m].
Curve front_from_snapshots(const std::string& run_dir, int phase, double dx);

struct Window {
  double lo, hi;
};
//! Centred box average of y over a width `w` of x (nan counted as zero), at the curve's own abscissae:
//! compares a sampled signal at the time resolution of a digitised reference. The mean of the linear
//! interpolant over [x - w/2, x + w/2] clipped to the record (the box's ends interpolated).
Curve box_average(const Curve& c, double w);
//! Largest y on the window (nan values skipped) and its abscissa; nan,nan if there is none.
void peak(const Curve& c, Window w, double& y_max, double& x_at);
//! Trapezoid integral of y over the window (nan values count as zero: no water = zero gauge pressure);
//! the curve is clipped to the window by linear interpolation at its ends.
double impulse(const Curve& c, Window w);
//! The shape of one pulse on a window: peak and its abscissa, impulse, 10-90 % rise time (the last
//! crossings of 0.1 and 0.9 of the peak before it) and the width at half maximum (the crossings of
//! half the peak around it), crossings interpolated linearly; nan where a crossing is not on the window,
//! falls in a gap of no data between samples with data (no data before the first or after the last sample
//! with data counts as zero: a dry probe), or the peak is not positive.
struct Pulse {
  double peak = 0, x_peak = 0, impulse = 0, rise = 0, fwhm = 0;
};
Pulse pulse(const Curve& c, Window w);
//! A two-phase run's probe record with its gaps bridged, for the integral measures (impulse, box average, noise):
//! a sample without data between two samples with data (the fluid kernel sum below the run's threshold: little or no fluid, a hole in
//! the fluid, not the atmosphere) takes the linear interpolation of its two neighbours with data; no data
//! before the first or after the last sample with data stays nan (a dry probe: zero gauge in the measures).
//! Only gaps up to max_gap long (in x) are bridged: a longer one is missing data that no interpolation restores, and
//! stays nan (zero gauge in the measures; report it). A water-only run's gap is a dry probe (zero gauge): do not bridge it.
Curve bridge_gaps(const Curve& c, double max_gap);
//! Time spanned by the gaps of c (runs of samples without data between samples with data) on x >= x0:
//! from the last sample with data before a gap to the first after it.
double gap_time(const Curve& c, double x0);
//! RMS over x >= x0 of y - box_average(y, width) (nan as zero): the content of the signal faster than 1/width.
double noise_rms(const Curve& c, double x0, double width);
//! RMS of sim(x_k) - ref(x_k) over the reference points x_k in the window that lie inside the
//! simulated range; sim is interpolated linearly (gsl_interp_linear). `used` = points compared.
double rms_diff(const Curve& sim, const Curve& ref, Window w, int& used);

}  // namespace sph::app::validate
