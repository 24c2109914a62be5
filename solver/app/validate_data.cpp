//! \file validate_data.cpp
//! \brief Curves and metrics of `slamsph validate-case` (see validate_data.hpp). Snapshots are read
//! with the HDF5 C API (/fluid/position N x 3, /fluid/phase, attribute "time"); interpolation uses
//! GSL (gsl_interp_linear on the strictly increasing simulation abscissae).
#include "app/validate_data.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cases/builders.hpp"
#include "core/error.hpp"
#include "version.hpp"

namespace sph::app::validate {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A probe sample without data (nan: no particle within reach) taken as zero gauge pressure.
double gauge(double y) { return std::isnan(y) ? 0.0 : y; }

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(line);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

std::vector<double> read_h5(hid_t file, const char* name) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0) throw InputError(std::string("snapshot has no dataset ") + name);
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> out(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (n > 0) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(set);
  return out;
}
}  // namespace

Table read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read " + path);
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.header.push_back(line);
      continue;
    }
    const auto f = split(line, ',');
    if (t.names.empty()) {
      if (f.size() < 2) throw InputError(path + ": the column line '" + line + "' has fewer than two columns");
      t.names = f;
      continue;
    }
    if (f.size() < t.names.size()) continue;  // a truncated last line of a killed run
    std::vector<double> row;
    for (std::size_t k = 0; k < t.names.size(); ++k) {  // text cells (e.g. a body name) and empty cells read as NaN
      char* end = nullptr;
      const double v = std::strtod(f[k].c_str(), &end);
      row.push_back(end == f[k].c_str() ? kNaN : v);
    }
    for (std::size_t k = 0; k < t.names.size(); ++k)
      if (f[k] == "nan" || f[k] == "-nan") row[k] = kNaN;
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::size_t Table::col(const std::string& prefix) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].rfind(prefix, 0) == 0) return i;
  throw InputError("no column " + prefix + " (columns: " + (names.empty() ? std::string("none") : names.front() + " ...") + ")");
}

namespace {
Curve curve(const Table& t, std::size_t cx, std::size_t cy) {
  Curve c;
  c.header = t.header;
  c.x_name = t.names[cx];
  c.y_name = t.names[cy];
  for (const auto& r : t.rows) {
    c.x.push_back(r[cx]);
    c.y.push_back(r[cy]);
  }
  return c;
}
}  // namespace

Curve read_csv(const std::string& path) {
  const Table t = read_table(path);
  for (const auto& r : t.rows)
    if (!std::isfinite(r[0]) || !std::isfinite(r[1])) throw InputError(path + ": a data row holds a non-number");
  if (t.rows.empty()) throw InputError(path + " holds no data rows");
  return curve(t, 0, 1);
}

Curve read_probe(const std::string& probes_csv, const std::string& probe) {
  const Table t = read_table(probes_csv);
  return curve(t, 0, t.col("p_" + probe + "[Pa]"));
}

std::map<std::string, std::pair<double, double>> read_points(const std::string& path, bool vertical_last) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read " + path);
  std::map<std::string, std::pair<double, double>> out;
  std::string line;
  bool names_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!names_seen) {  // the column line
      names_seen = true;
      continue;
    }
    const auto f = split(line, ',');
    if (f.size() < 3) throw InputError(path + ": the row '" + line + "' needs a name and two coordinates");
    out[f[0]] = {std::strtod(f[1].c_str(), nullptr), std::strtod((vertical_last ? f.back() : f[2]).c_str(), nullptr)};
  }
  return out;
}

void mark_used(const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream((std::filesystem::path(dir) / "used.stamp").string()) << "used by a validation driver at git " << kGitSha << "\n";
}

std::vector<std::pair<double, std::string>> snapshot_files(const std::string& run_dir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<double, std::string>> files;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  for (const auto& e : fs::directory_iterator(run_dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("particles_", 0) != 0 || e.path().extension() != ".h5") continue;
    const hid_t file = H5Fopen(e.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) throw InputError("cannot open snapshot " + e.path().string());
    double t = kNaN;
    const hid_t a = H5Aopen(file, "time", H5P_DEFAULT);
    if (a >= 0) {
      H5Aread(a, H5T_NATIVE_DOUBLE, &t);
      H5Aclose(a);
    }
    H5Fclose(file);
    if (std::isfinite(t)) files.emplace_back(t, e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Snapshot read_snapshot(const std::string& path, double t) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw InputError("cannot open snapshot " + path);
  Snapshot s;
  s.t = t;
  s.x = read_h5(file, "/fluid/position");
  s.p = read_h5(file, "/fluid/pressure");
  s.rho = read_h5(file, "/fluid/density");
  s.phase = read_h5(file, "/fluid/phase");
  s.wall_x = read_h5(file, "/walls/position");
  s.wall_p = read_h5(file, "/walls/pressure");
  H5Fclose(file);
  return s;
}

Curve front_from_snapshots(const std::string& run_dir, int phase, double dx) {
  std::vector<std::pair<double, double>> pts;
  for (const auto& [t, path] : snapshot_files(run_dir)) {
    const Snapshot s = read_snapshot(path, t);
    double x_max = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.phase.size(); ++i)
      if (static_cast<int>(s.phase[i]) == phase) x_max = std::max(x_max, s.x[3 * i]);
    if (std::isfinite(x_max)) pts.emplace_back(t, x_max + 0.5 * dx);
  }
  if (pts.empty()) throw InputError("no snapshot with particles of phase " + std::to_string(phase) + " in " + run_dir);
  Curve c;
  c.x_name = "t[s]";
  c.y_name = "x_front[m]";
  for (const auto& [t, x] : pts)
    if (c.x.empty() || t > c.x.back()) {
      c.x.push_back(t);
      c.y.push_back(x);
    }
  return c;
}

Curve box_average(const Curve& c, double w) {
  Curve out = c;
  const std::size_t n = c.x.size();
  if (n < 2) return out;
  auto y_at = [&](std::size_t k) { return gauge(c.y[k]); };
  std::vector<double> cum(n, 0.0);  // running trapezoid integral of y (nan as zero) at the samples
  for (std::size_t k = 0; k + 1 < n; ++k) cum[k + 1] = cum[k] + 0.5 * (y_at(k) + y_at(k + 1)) * std::max(c.x[k + 1] - c.x[k], 0.0);
  // the running integral of the linear interpolant at x in segment j (x_j <= x <= x_j+1)
  auto integral = [&](std::size_t j, double x) {
    const double dx = c.x[j + 1] - c.x[j];
    if (dx <= 0.0) return cum[j];
    const double yx = y_at(j) + (y_at(j + 1) - y_at(j)) * (x - c.x[j]) / dx;
    return cum[j] + 0.5 * (y_at(j) + yx) * (x - c.x[j]);
  };
  // the box [x - w/2, x + w/2] clipped to the record, its ends interpolated (not snapped to samples, which
  // could make it lopsided by a sample)
  std::size_t j_lo = 0, j_hi = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = std::max(c.x[k] - 0.5 * w, c.x.front()), b = std::min(c.x[k] + 0.5 * w, c.x.back());
    while (j_lo + 2 < n && c.x[j_lo + 1] <= a) ++j_lo;
    while (j_hi + 2 < n && c.x[j_hi + 1] <= b) ++j_hi;
    out.y[k] = b > a ? (integral(j_hi, b) - integral(j_lo, a)) / (b - a) : y_at(k);
  }
  return out;
}

void peak(const Curve& c, Window w, double& y_max, double& x_at) {
  y_max = kNaN;
  x_at = kNaN;
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    if (c.x[k] < w.lo || c.x[k] > w.hi || std::isnan(c.y[k])) continue;
    if (std::isnan(y_max) || c.y[k] > y_max) {
      y_max = c.y[k];
      x_at = c.x[k];
    }
  }
}

double impulse(const Curve& c, Window w) {
  auto y_at = [&](std::size_t k) { return gauge(c.y[k]); };
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < c.x.size(); ++k) {
    const double x0 = c.x[k], x1 = c.x[k + 1];
    if (x1 <= x0 || x1 <= w.lo || x0 >= w.hi) continue;  // repeated abscissae (a vertical rise) add nothing
    const double a = std::max(x0, w.lo), b = std::min(x1, w.hi);
    const double y0 = y_at(k), y1 = y_at(k + 1);
    const double ya = y0 + (y1 - y0) * (a - x0) / (x1 - x0), yb = y0 + (y1 - y0) * (b - x0) / (x1 - x0);
    sum += 0.5 * (ya + yb) * (b - a);
  }
  return sum;
}

Pulse pulse(const Curve& c, Window w) {
  Pulse P;
  peak(c, w, P.peak, P.x_peak);
  P.impulse = impulse(c, w);
  P.rise = P.fwhm = kNaN;
  if (std::isnan(P.peak) || P.peak <= 0.0) return P;  // rise and width of a positive pulse only
  std::size_t ip = 0;
  while (ip < c.x.size() && c.x[ip] != P.x_peak) ++ip;
  // No data before the first sample with data on the window (a probe still dry) or after the last one counts
  // as zero gauge pressure; no data between samples with data (a gap: in a two-phase run, no particle of either
  // phase within reach, not the atmosphere) leaves a crossing there undetermined (nan).
  std::size_t k_first = c.x.size(), k_last = 0;
  for (std::size_t k = 0; k < c.x.size(); ++k)
    if (c.x[k] >= w.lo && c.x[k] <= w.hi && !std::isnan(c.y[k])) k_first = std::min(k_first, k), k_last = k;
  auto in_gap = [&](std::size_t k) { return std::isnan(c.y[k]) && k > k_first && k < k_last; };
  auto y_at = [&](std::size_t k) { return gauge(c.y[k]); };
  // the last upward crossing of `level` before the peak / the first downward one after it
  auto before = [&](double level) {
    for (std::size_t k = ip; k > 0; --k)
      if (c.x[k - 1] < w.lo || in_gap(k - 1)) return kNaN;
      else if (y_at(k - 1) < level)
        return c.x[k - 1] + (c.x[k] - c.x[k - 1]) * (level - y_at(k - 1)) / (y_at(k) - y_at(k - 1));
    return kNaN;
  };
  auto after = [&](double level) {
    for (std::size_t k = ip; k + 1 < c.x.size(); ++k)
      if (c.x[k + 1] > w.hi || in_gap(k + 1)) return kNaN;
      else if (y_at(k + 1) < level) return c.x[k] + (c.x[k + 1] - c.x[k]) * (y_at(k) - level) / (y_at(k) - y_at(k + 1));
    return kNaN;
  };
  P.rise = before(0.9 * P.peak) - before(0.1 * P.peak);
  P.fwhm = after(0.5 * P.peak) - before(0.5 * P.peak);
  return P;
}

namespace {
// Calls f(last, k) for every gap of c: samples last and k have data, those between them have none.
template <class F>
void for_each_gap(const Curve& c, F&& f) {
  std::size_t last = c.x.size();  // the last sample with data so far
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    if (std::isnan(c.y[k])) continue;
    if (last != c.x.size() && k > last + 1) f(last, k);
    last = k;
  }
}
}  // namespace

Curve bridge_gaps(const Curve& c, double max_gap) {
  Curve out = c;
  for_each_gap(c, [&](std::size_t a, std::size_t b) {
    const double span = c.x[b] - c.x[a];
    if (span > max_gap) return;
    for (std::size_t j = a + 1; j < b; ++j)
      out.y[j] = span > 0.0 ? c.y[a] + (c.y[b] - c.y[a]) * (c.x[j] - c.x[a]) / span : c.y[a];
  });
  return out;
}

double gap_time(const Curve& c, double x0) {
  double sum = 0.0;
  for_each_gap(c, [&](std::size_t a, std::size_t b) { sum += std::max(0.0, c.x[b] - std::max(c.x[a], x0)); });
  return sum;
}

double noise_rms(const Curve& c, double x0, double width) {
  const Curve smooth = box_average(c, width);
  double s2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    if (c.x[k] < x0) continue;
    const double y = gauge(c.y[k]);
    s2 += (y - smooth.y[k]) * (y - smooth.y[k]);
    ++n;
  }
  return n > 0 ? std::sqrt(s2 / n) : kNaN;
}

double rms_diff(const Curve& sim, const Curve& ref, Window w, int& used) {
  std::vector<double> xs, ys;  // strictly increasing abscissae, no-data values as zero
  for (std::size_t k = 0; k < sim.x.size(); ++k)
    if (xs.empty() || sim.x[k] > xs.back()) {
      xs.push_back(sim.x[k]);
      ys.push_back(gauge(sim.y[k]));
    }
  used = 0;
  if (xs.size() < 2) return kNaN;
  gsl_interp* interp = gsl_interp_alloc(gsl_interp_linear, xs.size());
  gsl_interp_accel* acc = gsl_interp_accel_alloc();
  gsl_interp_init(interp, xs.data(), ys.data(), xs.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < ref.x.size(); ++k) {
    const double x = ref.x[k];
    if (x < w.lo || x > w.hi || x < xs.front() || x > xs.back()) continue;
    double y = 0.0;
    if (gsl_interp_eval_e(interp, xs.data(), ys.data(), x, acc, &y) != GSL_SUCCESS) continue;
    sum += (y - ref.y[k]) * (y - ref.y[k]);
    ++used;
  }
  gsl_interp_accel_free(acc);
  gsl_interp_free(interp);
  return used > 0 ? std::sqrt(sum / used) : kNaN;
}

namespace {
template <int D>
std::map<std::string, std::vector<double>> points_of(const run::CaseSpec& spec) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [name, x] : cases::build_scene<D>(spec).points)
    for (int d = 0; d < D; ++d) out[name].push_back(x[d]);
  return out;
}
}  // namespace

std::map<std::string, std::vector<double>> builder_points(const run::CaseSpec& spec) {
  return spec.dim == 1 ? points_of<1>(spec) : spec.dim == 2 ? points_of<2>(spec) : points_of<3>(spec);
}

}  // namespace sph::app::validate
