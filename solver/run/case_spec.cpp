//! \file case_spec.cpp
//! \brief Case-file parsing and validation (see case_spec.hpp). Ranges: dx in (0, 10] m,
//! h/dx in [1, 3] (the Gaussian support 3h must stay a few dx), CFL in (0, 1], densities and sound
//! speeds > 0, gamma in (1, 20].
#include "run/case_spec.hpp"

#include <algorithm>
#include <sstream>

#include "core/error.hpp"
#include "io/table_reader.hpp"
#include "particles/particles.hpp"

namespace sph::run {

using io::TableReader;

int CaseSpec::phase_index(const std::string& name, const std::string& key) const {
  for (std::size_t k = 0; k < phases.size(); ++k)
    if (phases[k].name == name) return static_cast<int>(k);
  std::string list;
  for (const auto& p : phases) list += (list.empty() ? "\"" : ", \"") + p.name + "\"";
  throw InputError(key + " = \"" + name + "\" names no phase (phases: " + list + ")");
}

int CaseSpec::body_index(const std::string& name, const std::string& key) const {
  for (std::size_t k = 0; k < bodies.size(); ++k)
    if (bodies[k].name == name) return static_cast<int>(k);
  throw InputError(key + " = \"" + name + "\" names no [[body]]");
}

eos::Tait CaseSpec::eos(int k) const {
  const PhaseSpec& p = phases.at(static_cast<std::size_t>(k));
  return eos::Tait(p.rho0, p.c0, p.gamma, eos::cutoff_clips(numerics.pressure_cutoff, k == 0));
}

namespace {

NumericsSpec read_numerics(const toml::table* t, io::KeyLog* log) {
  NumericsSpec n;
  if (t == nullptr) return n;
  TableReader r(*t, "numerics", log);
  n.kernel = r.choice("kernel", n.kernel, {"gaussian"});
  n.h_over_dx = r.real("h_over_dx", n.h_over_dx, 1.0, 3.0);
  n.riemann.kind = riemann::parse_kind(r.string("riemann", riemann::to_string(n.riemann.kind)), "numerics.riemann");
  n.riemann.limiter_alpha = r.real("limiter_alpha", n.riemann.limiter_alpha, 0.0, 10.0);
  n.wall_riemann = r.choice("wall_riemann", n.wall_riemann, {"pvrs", "same"});
  if (t->contains("well_balanced"))
    throw InputError("numerics.well_balanced was replaced by numerics.u_star_dp: well_balanced = true is u_star_dp = "
                     "\"hydrostatic\", false is \"eq4\" (allowed: \"eq4\", \"hydrostatic\", \"renormalised\")");
  n.u_star_dp = r.choice("u_star_dp", n.u_star_dp, {"eq4", "hydrostatic", "renormalised"});
  n.u_star_dp_limit = r.choice("u_star_dp_limit", n.u_star_dp_limit, {"dissipative", "none"});
  n.dummy_pressure = r.choice("dummy_pressure", n.dummy_pressure, {"per_phase_max", "per_phase", "all_phases"});
  n.cfl = r.real("cfl", n.cfl, 0.0, 1.0, true);
  n.pressure_cutoff = eos::parse_pressure_cutoff(r.string("pressure_cutoff", eos::to_string(n.pressure_cutoff)),
                                                 "numerics.pressure_cutoff");
  n.dt_fixed = r.real("dt_fixed", n.dt_fixed, 0.0, 1.0);
  n.dt_min = r.real("dt_min", n.dt_min, 0.0, 1.0, true);
  n.gravity_ramp_time = r.real("gravity_ramp_time", n.gravity_ramp_time, 0.0, 1e6);
  n.probe_min_kernel_sum = r.real("probe_min_kernel_sum", n.probe_min_kernel_sum, 0.0, 1.0);
  r.finish();
  return n;
}

ShiftingSpec read_shifting(const toml::table* t, int dim, io::KeyLog* log) {
  ShiftingSpec s;
  if (t == nullptr) return s;
  TableReader r(*t, "shifting", log);
  s.model = r.choice("model", s.model, {"none", "multiphase"});
  s.coefficient = r.real("coefficient", s.coefficient, 0.0, 100.0);
  s.velocity = r.choice("velocity", s.velocity, {"global_max", "local"});
  s.max_shift_over_dx = r.real("max_shift_over_dx", s.max_shift_over_dx, 0.0, 1.0);
  s.density = r.choice("density", s.density, {"none", "mass_consistent"});
  r.finish();
  if (s.model != "none" && dim < 2)
    throw InputError("shifting.model = \"" + s.model + "\" needs case.dimension 2 or 3 (the free-surface detection is 2D/3D); use \"none\" in 1D");
  return s;
}

FreeSurfaceSpec read_free_surface(const toml::table* t, int dim, io::KeyLog* log) {
  FreeSurfaceSpec s;
  s.div_r_threshold = dim == 3 ? 2.4 : dim == 2 ? 1.5 : 0.75;  // method.md §7.3 (half-plane values 1.234 / 1.968)
  if (t == nullptr) return s;
  TableReader r(*t, "free_surface", log);
  s.div_r_threshold = r.real("div_r_threshold", s.div_r_threshold, 0.0, 3.0);
  s.lambda_threshold = r.real("lambda_threshold", s.lambda_threshold, 0.0, 1.0);
  s.splash_lambda = r.real("splash_lambda", s.splash_lambda, 0.0, 1.0);
  s.vicinity_over_h = r.real("vicinity_over_h", s.vicinity_over_h, 0.0, 3.0);
  if (s.splash_lambda > s.lambda_threshold)
    throw InputError("free_surface.splash_lambda = " + std::to_string(s.splash_lambda) + " must not exceed free_surface.lambda_threshold = " +
                     std::to_string(s.lambda_threshold));
  r.finish();
  return s;
}

RunSpec read_run(const toml::table* t, io::KeyLog* log) {
  if (t == nullptr) throw InputError("[run] is missing (it needs t_end and dx)");
  TableReader r(*t, "run", log);
  RunSpec s;
  s.t_end = r.real("t_end", std::nullopt, 0.0, 1e6, true);
  s.dx = r.real("dx", std::nullopt, 0.0, 10.0, true);
  s.output_interval = r.real("output_interval", s.output_interval, 0.0, 1e6);
  s.probe_interval = r.real("probe_interval", s.probe_interval, 0.0, 1e6);
  s.progress_seconds = r.real("progress_seconds", s.progress_seconds, 0.0, 1e6);
  s.max_steps = r.integer("max_steps", s.max_steps, 1, 1000000000000L);
  r.finish();
  return s;
}

}  // namespace

CaseSpec parse_case(toml::table root, const std::vector<std::string>& overrides, const std::string& source, io::KeyLog* log) {
  for (const auto& o : overrides) io::apply_override(root, o);
  CaseSpec s;
  s.source_path = source;
  s.overrides = overrides;
  s.key_log = log;
  TableReader top(root, "", log);
  {
    const toml::table* c = top.table("case", true);
    TableReader r(*c, "case", log);
    s.id = r.string("id", std::nullopt);
    s.builder = r.string("builder", std::nullopt);
    s.title = r.string("title", std::string());
    s.reference = r.string("reference", std::string());
    s.dim = static_cast<int>(r.integer("dimension", std::nullopt, 1, 3));
    r.finish();
  }
  const std::size_t D = static_cast<std::size_t>(s.dim);
  const auto phases = top.tables("phase");
  if (phases.empty()) throw InputError("[[phase]] is missing: at least one fluid phase is needed");
  if (phases.size() > kMaxPhases)
    throw InputError("[[phase]]: " + std::to_string(phases.size()) + " phases declared, at most " + std::to_string(kMaxPhases) +
                     " are allowed");
  for (std::size_t k = 0; k < phases.size(); ++k) {
    TableReader r(*phases[k], "phase[" + std::to_string(k) + "]", log);
    PhaseSpec p;
    p.name = r.string("name", std::nullopt);
    const std::string eos = r.choice("eos", std::string("tait"), {"tait"});
    (void)eos;
    p.rho0 = r.real("rho0", std::nullopt, 0.0, 1e5, true);
    p.c0 = r.real("c0", std::nullopt, 0.0, 1e5, true);
    p.gamma = r.real("gamma", std::nullopt, 1.0, 20.0, true);
    r.finish();
    for (const auto& q : s.phases)
      if (q.name == p.name) throw InputError("phase[" + std::to_string(k) + "].name = \"" + p.name + "\" is used twice");
    s.phases.push_back(p);
  }
  s.numerics = read_numerics(top.table("numerics", false), log);
  s.shifting = read_shifting(top.table("shifting", false), s.dim, log);
  s.free_surface = read_free_surface(top.table("free_surface", false), s.dim, log);
  s.run = read_run(top.table("run", false), log);
  {
    std::vector<Real> g0(D, 0.0);
    if (D >= 2) g0[D - 1] = -9.81;
    s.gravity = g0;
    if (const toml::table* g = top.table("gravity", false)) {
      TableReader r(*g, "gravity", log);
      s.gravity = r.reals("g", g0, D, -1e4, 1e4);
      r.finish();
    }
  }
  {
    const toml::table* d = top.table("domain", true);
    TableReader r(*d, "domain", log);
    s.domain_min = r.reals("min", std::nullopt, D, -1e6, 1e6);
    s.domain_max = r.reals("max", std::nullopt, D, -1e6, 1e6);
    r.finish();
    for (std::size_t i = 0; i < D; ++i)
      if (!(s.domain_max[i] > s.domain_min[i]))
        throw InputError("domain.max[" + std::to_string(i) + "] must be greater than domain.min[" + std::to_string(i) + "]");
  }
  for (const toml::table* b : top.tables("body")) {
    TableReader r(*b, "body[" + std::to_string(s.bodies.size()) + "]", log);
    BodySpec bs;
    bs.name = r.string("name", std::nullopt);
    bs.motion = r.choice("motion", bs.motion, {"free", "prescribed"});
    bs.mass = r.real("mass", bs.motion == "free" ? std::nullopt : std::optional<Real>(1.0), 0.0, 1e12, true);
    if (D == 3) {
      bs.inertia_3d = r.reals("inertia", std::vector<Real>(3, 0.0), 3, 0.0, 1e12);
      bs.inertia_products = r.reals("inertia_products", std::vector<Real>(3, 0.0), 3, -1e12, 1e12);
      bs.angular_velocity = r.reals("angular_velocity", std::vector<Real>(3, 0.0), 3, -1e5, 1e5);
    } else {
      bs.inertia = r.real("inertia", 0.0, 0.0, 1e12);
    }
    bs.velocity = r.reals("velocity", std::vector<Real>(D, 0.0), D, -1e4, 1e4);
    bs.acceleration = r.reals("acceleration", std::vector<Real>(D, 0.0), D, -1e6, 1e6);
    bs.span = r.real("span", 1.0, 0.0, 1e4, true);
    const std::vector<std::string> dofs = D == 1 ? std::vector<std::string>{"x"}
                                          : D == 2 ? std::vector<std::string>{"x", "y", "rotation"}
                                                   : std::vector<std::string>{"x", "y", "z", "rx", "ry", "rz", "rotation"};
    bs.lock = r.strings("lock", {}, dofs);
    r.finish();
    for (const auto& q : s.bodies)
      if (q.name == bs.name) throw InputError(r.path("name") + " = \"" + bs.name + "\" is used twice");
    s.bodies.push_back(bs);
  }
  for (const toml::table* p : top.tables("probe")) {
    TableReader r(*p, "probe[" + std::to_string(s.probes.size()) + "]", log);
    ProbeSpec ps;
    ps.name = r.string("name", std::nullopt);
    ps.at = r.string("at", std::string());
    if (ps.at.empty()) ps.position = r.reals("position", std::nullopt, D, -1e6, 1e6);
    else if (p->contains("position"))
      throw InputError(r.path("at") + " = \"" + ps.at + "\" and " + r.path("position") +
                       " are both given: a probe is placed either at a builder's named point or at a position");
    ps.body = r.string("body", std::string());
    ps.diameter = r.real("diameter", 0.0, 0.0, 1e3);
    if (ps.diameter > 0.0) {
      if (D == 1) throw InputError(r.path("diameter") + " = " + std::to_string(ps.diameter) + ": a sensor face needs 2D or 3D (allowed in 1D: 0)");
      ps.normal = r.reals("normal", std::nullopt, D, -1e6, 1e6);
      Real n2 = 0;
      for (Real c : ps.normal) n2 += c * c;
      if (!(n2 > 0.0)) throw InputError(r.path("normal") + " must be a nonzero vector (the sensor face's normal)");
    } else if (p->contains("normal")) {
      throw InputError(r.path("normal") + " is given without " + r.path("diameter") + " > 0 (a point probe has no face)");
    }
    r.finish();
    if (!ps.body.empty()) s.body_index(ps.body, r.path("body"));
    for (std::size_t i = 0; i < ps.position.size(); ++i)
      if (ps.position[i] < s.domain_min[i] || ps.position[i] > s.domain_max[i])
        throw InputError("probe \"" + ps.name + "\" position[" + std::to_string(i) + "] lies outside the domain");
    s.probes.push_back(ps);
  }
  if (const toml::table* g = top.table("geometry", false)) s.geometry = *g;
  top.finish();
  return s;
}

CaseSpec load_case(const std::string& path, const std::vector<std::string>& overrides, io::KeyLog* log) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "case file " << path << ": " << e.description();
    if (e.source().begin.line > 0) msg << " (line " << e.source().begin.line << ", column " << e.source().begin.column << ")";
    throw InputError(msg.str());
  }
  return parse_case(std::move(root), overrides, path, log);
}

toml::table to_toml(const CaseSpec& s) {
  auto arr = [](const std::vector<Real>& v) {
    toml::array a;
    for (Real x : v) a.push_back(x);
    return a;
  };
  toml::table t;
  t.insert("case", toml::table{{"id", s.id}, {"builder", s.builder}, {"title", s.title}, {"reference", s.reference},
                               {"dimension", s.dim}});
  toml::array phases;
  for (const auto& p : s.phases)
    phases.push_back(toml::table{{"name", p.name}, {"eos", "tait"}, {"rho0", p.rho0}, {"c0", p.c0}, {"gamma", p.gamma}});
  t.insert("phase", phases);
  const auto& n = s.numerics;
  t.insert("numerics", toml::table{{"kernel", n.kernel},
                                   {"h_over_dx", n.h_over_dx},
                                   {"riemann", riemann::to_string(n.riemann.kind)},
                                   {"limiter_alpha", n.riemann.limiter_alpha},
                                   {"wall_riemann", n.wall_riemann},
                                   {"u_star_dp", n.u_star_dp},
                                   {"u_star_dp_limit", n.u_star_dp_limit},
                                   {"dummy_pressure", n.dummy_pressure},
                                   {"cfl", n.cfl},
                                   {"pressure_cutoff", eos::to_string(n.pressure_cutoff)},
                                   {"dt_fixed", n.dt_fixed},
                                   {"dt_min", n.dt_min},
                                   {"gravity_ramp_time", n.gravity_ramp_time},
                                   {"probe_min_kernel_sum", n.probe_min_kernel_sum}});
  t.insert("shifting", toml::table{{"model", s.shifting.model},
                                   {"coefficient", s.shifting.coefficient},
                                   {"velocity", s.shifting.velocity},
                                   {"max_shift_over_dx", s.shifting.max_shift_over_dx},
                                   {"density", s.shifting.density}});
  t.insert("free_surface", toml::table{{"div_r_threshold", s.free_surface.div_r_threshold},
                                       {"lambda_threshold", s.free_surface.lambda_threshold},
                                       {"splash_lambda", s.free_surface.splash_lambda},
                                       {"vicinity_over_h", s.free_surface.vicinity_over_h}});
  t.insert("run", toml::table{{"t_end", s.run.t_end},
                              {"dx", s.run.dx},
                              {"output_interval", s.run.output_interval},
                              {"probe_interval", s.run.probe_interval},
                              {"progress_seconds", s.run.progress_seconds},
                              {"max_steps", s.run.max_steps}});
  t.insert("gravity", toml::table{{"g", arr(s.gravity)}});
  t.insert("domain", toml::table{{"min", arr(s.domain_min)}, {"max", arr(s.domain_max)}});
  toml::array probes;
  for (const auto& p : s.probes) {
    toml::table pt{{"name", p.name}};
    if (p.at.empty()) pt.insert("position", arr(p.position));
    else pt.insert("at", p.at);
    if (!p.body.empty()) pt.insert("body", p.body);
    if (p.diameter > 0.0) {
      pt.insert("diameter", p.diameter);
      pt.insert("normal", arr(p.normal));
    }
    probes.push_back(pt);
  }
  if (!probes.empty()) t.insert("probe", probes);
  toml::array bodies;
  for (const auto& b : s.bodies) {
    toml::array lock;
    for (const auto& l : b.lock) lock.push_back(l);
    toml::table bt{{"name", b.name}, {"motion", b.motion}, {"mass", b.mass}, {"velocity", arr(b.velocity)},
                   {"acceleration", arr(b.acceleration)}, {"lock", lock}, {"span", b.span}};
    if (s.dim == 3) {
      bt.insert("inertia", arr(b.inertia_3d));
      bt.insert("inertia_products", arr(b.inertia_products));
      bt.insert("angular_velocity", arr(b.angular_velocity));
    } else {
      bt.insert("inertia", b.inertia);
    }
    bodies.push_back(bt);
  }
  if (!bodies.empty()) t.insert("body", bodies);
  t.insert("geometry", s.geometry);
  return t;
}

std::string resolved_text(const CaseSpec& spec) {
  std::ostringstream o;
  o << to_toml(spec);
  return o.str();
}

}  // namespace sph::run
