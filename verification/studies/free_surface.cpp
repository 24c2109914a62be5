//! \file free_surface.cpp
//! \brief Verification study free_surface (method.md §7.3, Marrone et al. 2010): the detection of
//! physics/free_surface.hpp on a square, a disc, a tank with Adami walls, a cube and a 3D tank, regular and jittered,
//! with an isolated particle: precision and recall against the outer particle layer, the RMS angle of the outward
//! normal farther than 3h from any wall dummy (within 3h: reported). Bounds: checks.toml.
//! Writes detection.dat, detection.tex (one line per shape and jitter) and shape_*.dat.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>

#include "core/error.hpp"
#include "harness/checks.hpp"
#include "harness/study_args.hpp"
#include "io/table_reader.hpp"
#include "physics/free_surface.hpp"
#include "version.hpp"

namespace {
namespace fs = std::filesystem;
using sph::Index;
using sph::Real;
constexpr Real kPi = 3.14159265358979323846;
constexpr Real kDx = 1.0e-3;   // m (any: the detection is scale-free)
constexpr Real kRho = 1000.0;  // kg/m^3

template <int D>
struct Shape {
  std::string name;
  sph::Fluid<D> fluid;
  sph::Walls<D> walls;
  std::vector<char> truth;            //!< by particle id: 1 = on the surface
  std::vector<sph::Vec<D>> n_exact;   //!< by id: exact outward normal (zero: not compared)
  std::vector<char> must_be_splash;   //!< by id: isolated particles
};

template <int D>
void add_fluid(Shape<D>& s, const sph::Vec<D>& x, bool surface, const sph::Vec<D>& n = sph::Vec<D>::Zero(), bool splash = false) {
  s.fluid.add(x, sph::Vec<D>::Zero(), kRho, kRho * std::pow(kDx, D), 0);
  s.truth.push_back(surface ? 1 : 0);
  s.n_exact.push_back(n);
  s.must_be_splash.push_back(splash ? 1 : 0);
}

//! Box of n[d] particles per axis at ((i + 1/2) dx); the outer layer is the surface; `open_top` only
//! the top layer (a tank, with walls added by the caller). Normals on the faces (corners/edges: none).
template <int D>
void add_box(Shape<D>& s, const std::array<int, 3>& n, bool open_top) {
  const int total = n[0] * (D > 1 ? n[1] : 1) * (D > 2 ? n[2] : 1);
  for (int lin = 0; lin < total; ++lin) {
    std::array<int, 3> k{lin % n[0], (lin / n[0]) % (D > 1 ? n[1] : 1), lin / (n[0] * (D > 1 ? n[1] : 1))};
    sph::Vec<D> x, nrm = sph::Vec<D>::Zero();
    int faces = 0;
    for (int d = 0; d < D; ++d) {
      x[d] = (k[d] + 0.5) * kDx;
      const bool lo = k[d] == 0, hi = k[d] == n[d] - 1;
      if (open_top && d != D - 1) continue;
      if (open_top ? hi : (lo || hi)) {
        ++faces;
        nrm[d] = hi ? 1.0 : -1.0;
      }
    }
    add_fluid(s, x, faces > 0, faces == 1 ? nrm : sph::Vec<D>::Zero());
  }
}

//! Adami dummy layers around a tank of n[] water particles: `layers` below and at the sides, up to
//! `extra` rows above the water.
template <int D>
void add_tank_walls(Shape<D>& s, const std::array<int, 3>& n, int layers, int extra) {
  std::array<int, 3> lo{-layers, -layers, -layers}, hi{n[0] + layers, n[1] + layers, n[2] + layers};
  hi[D - 1] = n[D - 1] + extra;
  for (int k2 = (D > 2 ? lo[2] : 0); k2 < (D > 2 ? hi[2] : 1); ++k2)
    for (int k1 = lo[1]; k1 < hi[1]; ++k1)
      for (int k0 = lo[0]; k0 < hi[0]; ++k0) {
        const std::array<int, 3> k{k0, k1, k2};
        bool inside = true;
        for (int d = 0; d < D; ++d) inside = inside && k[d] >= 0 && (d == D - 1 || k[d] < n[d]);
        if (inside) continue;
        sph::Vec<D> x;
        for (int d = 0; d < D; ++d) x[d] = (k[d] + 0.5) * kDx;
        s.walls.add(x, 0);
      }
  s.walls.volume = std::pow(kDx, D);
  s.walls.motions.emplace_back();
}

template <int D>
void jitter(Shape<D>& s, Real eps, std::uint64_t seed) {
  if (eps <= 0) return;
  std::mt19937_64 gen(seed);
  for (auto& x : s.fluid.x)
    for (int d = 0; d < D; ++d) x[d] += eps * kDx * (2.0 * static_cast<Real>(gen() >> 11) * 0x1.0p-53 - 1.0);
}

struct Score {
  long tp = 0, fp = 0, fn = 0, n = 0, splash_ok = 0, splash_total = 0, n_normals = 0;
  double max_angle_deg = 0, rms_angle_deg = 0;   // surface particles farther than 3h from any wall dummy
  long n_normals_wall = 0;
  double rms_angle_wall_deg = 0;                 // within 3h of a wall dummy (reported, not checked)
  double precision() const { return tp + fp > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fp) : 1.0; }
  double recall() const { return tp + fn > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fn) : 1.0; }
};

template <int D>
Score classify(Shape<D>& s, const sph::physics::FreeSurfaceParams& prm, const fs::path& dump) {
  const Real h = 1.2 * kDx;
  const sph::kernels::Gaussian<D> W(h);
  sph::Vec<D> lo = s.fluid.x[0], hi = lo;
  for (const auto& x : s.fluid.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  for (const auto& x : s.walls.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Real cell = 3.0 * h;
  lo.array() -= cell;
  hi.array() += cell;
  sph::CellList<D> fc(lo, hi, cell), wc(lo, hi, cell);
  std::vector<sph::Vec<D>> sv;
  std::vector<Real> sr;
  std::vector<int> si;
  std::vector<Index> sx;
  const auto& order = fc.build(s.fluid.x);
  sph::permute(s.fluid.x, order, sv);
  sph::permute(s.fluid.u, order, sv);
  sph::permute(s.fluid.rho, order, sr);
  sph::permute(s.fluid.m, order, sr);
  sph::permute(s.fluid.phase, order, si);
  sph::permute(s.fluid.id, order, sx);
  if (s.walls.size() > 0) {
    const auto& wo = wc.build(s.walls.x);
    sph::permute(s.walls.x, wo, sv);
  } else {
    wc.build(s.walls.x);
  }
  sph::physics::SurfaceField<D> out;
  std::vector<Real> scratch;
  sph::physics::detect_free_surface(s.fluid, s.walls, fc, wc, W, prm, out, scratch);
  Score sc;
  std::ofstream o(dump);
  o << "# slamsph free_surface " << s.name << ", git " << sph::kGitSha << "\n# x[m] y[m]" << (D == 3 ? " z[m]" : "")
    << " class(0 interior,1 surface,2 splash) truth(1 surface) n_x n_y" << (D == 3 ? " n_z" : "") << "\n";
  double sum_a2 = 0, sum_w2 = 0;
  for (Index a = 0; a < s.fluid.n_local; ++a) {
    const std::size_t i = static_cast<std::size_t>(a), id = static_cast<std::size_t>(s.fluid.id[a]);
    const auto k = out.cls[i];
    const bool det = k == sph::physics::SurfaceClass::surface || k == sph::physics::SurfaceClass::splash;
    ++sc.n;
    if (s.must_be_splash[id]) {
      ++sc.splash_total;
      if (k == sph::physics::SurfaceClass::splash) ++sc.splash_ok;
    } else {
      sc.tp += det && s.truth[id];
      sc.fp += det && !s.truth[id];
      sc.fn += !det && s.truth[id];
    }
    if (k == sph::physics::SurfaceClass::surface && s.truth[id] && !s.n_exact[id].isZero()) {
      const Real c = std::clamp(out.normal[i].dot(s.n_exact[id]), -1.0, 1.0);
      const double ang = std::acos(c) * 180.0 / kPi;
      bool near_wall = false;
      for (const auto& xw : s.walls.x) near_wall = near_wall || (xw - s.fluid.x[a]).norm() < W.support_radius();
      if (near_wall) {
        sum_w2 += ang * ang;
        ++sc.n_normals_wall;
      } else {
        sc.max_angle_deg = std::max(sc.max_angle_deg, ang);
        sum_a2 += ang * ang;
        ++sc.n_normals;
      }
    }
    for (int d = 0; d < D; ++d) o << s.fluid.x[a][d] << " ";
    o << static_cast<int>(k) << " " << static_cast<int>(s.truth[id]);
    for (int d = 0; d < D; ++d) o << " " << out.normal[i][d];
    o << "\n";
  }
  sc.rms_angle_deg = sc.n_normals ? std::sqrt(sum_a2 / static_cast<double>(sc.n_normals)) : 0.0;
  sc.rms_angle_wall_deg = sc.n_normals_wall ? std::sqrt(sum_w2 / static_cast<double>(sc.n_normals_wall)) : 0.0;
  return sc;
}

Shape<2> square(int n) {
  Shape<2> s;
  s.name = "square";
  add_box<2>(s, {n, n, 1}, false);
  // an isolated particle, far (> 3h) from the patch
  add_fluid<2>(s, sph::Vec<2>(-10.0 * kDx, 0.5 * n * kDx), false, sph::Vec<2>::Zero(), true);
  return s;
}

Shape<2> disc(int rings) {
  Shape<2> s;
  s.name = "circle";
  add_fluid<2>(s, sph::Vec<2>::Zero(), rings == 0);
  for (int k = 1; k <= rings; ++k) {
    const int m = static_cast<int>(std::lround(2.0 * kPi * k));
    for (int j = 0; j < m; ++j) {
      const Real th = 2.0 * kPi * j / m;
      const sph::Vec<2> e(std::cos(th), std::sin(th));
      add_fluid<2>(s, k * kDx * e, k == rings, e);
    }
  }
  return s;
}

template <int D>
Shape<D> tank(const std::array<int, 3>& n) {
  Shape<D> s;
  s.name = D == 2 ? "tank" : "tank3d";
  add_box<D>(s, n, true);
  add_tank_walls<D>(s, n, 4, 5);
  return s;
}

Shape<3> cube(int n) {
  Shape<3> s;
  s.name = "cube";
  add_box<3>(s, {n, n, n}, false);
  add_fluid<3>(s, sph::Vec<3>(-10.0 * kDx, 0.5 * n * kDx, 0.5 * n * kDx), false, sph::Vec<3>::Zero(), true);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = sph::harness::parse_study_args(argc, argv, "free_surface");
    sph::io::TableReader top(args.checks, "");
    sph::io::TableReader study(*top.table("study", true), "study");
    const auto eps_list = study.reals("jitter", std::nullopt, 2, 0.0, 0.5);
    const long seed = study.integer("seed", std::nullopt, 0, 1L << 40);
    study.finish();
    const toml::table& br = *top.table("bounds", true);
    const auto b_p2 = sph::harness::read_min_bound(br, "bounds", "precision_2d");
    const auto b_r2 = sph::harness::read_min_bound(br, "bounds", "recall_2d");
    const auto b_p3 = sph::harness::read_min_bound(br, "bounds", "precision_3d");
    const auto b_r3 = sph::harness::read_min_bound(br, "bounds", "recall_3d");
    const auto b_ang = sph::harness::read_bound(br, "bounds", "normal_rms_deg");
    top.finish();

    // method.md §7.3 defaults (case_spec.cpp), with the near-surface band of 3h (shown in the figures)
    sph::physics::FreeSurfaceParams p2{1.5, 0.75, 0.2, 3.6 * kDx}, p3{2.4, 0.75, 0.2, 3.6 * kDx};
    sph::harness::CheckLog log("free_surface");
    std::ofstream table(fs::path(args.out) / "detection.dat");
    table << "# slamsph free_surface detection, h = 1.2 dx, git " << sph::kGitSha
          << "\n# shape dim jitter[dx] particles TP FP FN precision recall normal_rms[deg] normal_max[deg] splash_ok/splash normal_rms_near_wall[deg] n_near_wall\n";
    auto report = [&](const std::string& name, int dim, Real eps, const Score& sc) {
      table << name << " " << dim << " " << eps << " " << sc.n << " " << sc.tp << " " << sc.fp << " " << sc.fn << " " << sc.precision()
            << " " << sc.recall() << " " << sc.rms_angle_deg << " " << sc.max_angle_deg << " " << sc.splash_ok << "/" << sc.splash_total << " " << sc.rms_angle_wall_deg << " " << sc.n_normals_wall << "\n";
      const std::string tag = name + " (" + std::to_string(dim) + "D, jitter " + sph::harness::fmt(eps, 2) + " dx): ";
      const auto& bp = dim == 2 ? b_p2 : b_p3;
      const auto& brc = dim == 2 ? b_r2 : b_r3;
      log.at_least(tag + "precision", sc.precision(), bp.min, bp.why);
      log.at_least(tag + "recall", sc.recall(), brc.min, brc.why);
      if (sc.n_normals > 0) log.at_most(tag + "RMS normal angle error [deg]", sc.rms_angle_deg, b_ang.max, b_ang.why);
      if (sc.splash_total > 0)
        log.holds(tag + "isolated particle classed splash", sc.splash_ok == sc.splash_total,
                  "method.md §7.2: an isolated particle (no neighbour, lambda_min = 0) is in the splash set A_1 (not shifted)");
    };
    std::ofstream tex(fs::path(args.out) / "detection.tex");
    tex << "\\begin{tabular}{lrrrrrrr}\\toprule shape & jitter [$\\Delta x$] & particles & precision & recall & "
           "normal RMS [$^\\circ$] & normal max [$^\\circ$] & near-wall RMS [$^\\circ$]\\\\\\midrule\n";
    for (std::size_t e = 0; e < eps_list.size(); ++e) {
      const Real eps = eps_list[e];
      const std::uint64_t sd = static_cast<std::uint64_t>(seed) + e;
      auto run = [&](auto shape, const std::string& name, int dim, std::uint64_t stream, const auto& prm) {
        jitter(shape, eps, sd + stream);
        const Score sc = classify(shape, prm, fs::path(args.out) / ("shape_" + name + "_eps" + sph::harness::fmt(eps, 2) + ".dat"));
        report(name, dim, eps, sc);
        tex << name << " & " << eps << " & " << sc.n << " & " << sph::harness::fmt(sc.precision(), 4) << " & "
            << sph::harness::fmt(sc.recall(), 4) << " & " << sph::harness::fmt(sc.rms_angle_deg, 3) << " & "
            << sph::harness::fmt(sc.max_angle_deg, 3) << " & " << sph::harness::fmt(sc.rms_angle_wall_deg, 3) << "\\\\\n";
      };
      run(square(30), "square", 2, 0, p2);
      run(disc(15), "circle", 2, 100, p2);
      run(tank<2>({40, 20, 1}), "tank", 2, 200, p2);
      run(cube(14), "cube", 3, 300, p3);
      run(tank<3>({16, 16, 10}), "tank3d", 3, 400, p3);
    }
    tex << "\\bottomrule\\end{tabular}\n";
    std::cout << "free_surface: " << log.records().size() - log.failures() << " passed, " << log.failures() << " failed\n";
    return log.failures() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "free_surface: " << e.what() << "\n";
    return 2;
  }
}
