//! \file panel_study.cpp
//! \brief `slamsph panel-study DIR --tier T --out OUT [--list | --point NAME | --collect] [--threads N]`: the
//! insulation-panel validations (cases.md §B, §C). Each point of DIR/study.toml (U, deadrise) is an independent run of
//! DIR/<case> in OUT/<point>_<tier>/ (cached by configuration hash), one per process with --point (make validate -jN, a
//! job array); --collect measures them (panel_collect.cpp). --ladder / --rung DX: panel_ladder.cpp; --choices /
//! --choice NAME: panel_choices.cpp; --record / --restore: panel_records.cpp. The start and the clock: start_velocity.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "app/commands.hpp"
#include "app/study_cli.hpp"
#include "app/panel_study.hpp"
#include "app/run_summary.hpp"
#include "app/setup_check.hpp"
#include "app/validate_data.hpp"
#include "core/error.hpp"
#include "harness/checks.hpp"
#include "io/table_reader.hpp"
#include "run/runner.hpp"
#include "version.hpp"

namespace sph::app {

namespace {
namespace fs = std::filesystem;

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

PanelStudy read_panel_study(const std::string& dir, const std::string& tier) {
  PanelStudy s;
  s.dir = dir;
  s.tier = tier;
  s.toml = toml::parse_file((fs::path(dir) / "study.toml").string());
  io::TableReader top(s.toml, "");
  {
    io::TableReader st(*top.table("study", true), "study");
    st.string("driver", std::nullopt);
    s.case_file = (fs::path(dir) / st.string("case", std::nullopt)).string();
    s.start_height = st.real("start_height", std::nullopt, 0.0, 10.0, true);
    s.probes = st.strings("probes", {}, {});
    if (s.probes.empty()) throw InputError("study.toml: study.probes must name the probes to measure (the case's [[probe]] names)");
    s.base_point = st.string("base_point", std::nullopt);
    s.noise_width = st.real("noise_width", std::nullopt, 0.0, 1.0, true);
    s.after_contact = st.real("after_contact_fall", std::nullopt, 0.0, 10.0, true);
    s.field_times = st.real_list("field_times", std::vector<Real>{}, 0.0, 10.0);
    st.finish();
  }
  io::TableReader tiers(*top.table("tiers", true), "tiers");
  io::TableReader tr(*tiers.table(tier, true), "tiers." + tier);
  s.tier_set = tr.strings("set", {}, {});
  s.start_gap = tr.real("start_gap", std::nullopt, 0.0, 10.0, true);
  s.tier_why = tr.string("why", std::nullopt);
  tr.finish();
  for (const toml::table* p : top.tables("point")) {
    io::TableReader r(*p, "point[" + std::to_string(s.points.size()) + "]");
    PanelPoint pt;
    pt.name = r.string("name", std::nullopt);
    pt.U = r.real("velocity", std::nullopt, 0.0, 100.0, true);
    pt.deadrise = r.real("deadrise_deg", std::nullopt, -45.0, 45.0);
    pt.set = r.strings("set", {}, {});
    r.finish();
    for (const auto& q : s.points)
      if (q.name == pt.name) throw InputError("study.toml: point name \"" + pt.name + "\" is used twice");
    s.points.push_back(pt);
  }
  if (s.points.empty()) throw InputError("study.toml has no [[point]]");
  for (const toml::table* d : top.tables("data")) {
    io::TableReader r(*d, "data[" + std::to_string(s.data.size()) + "]");
    PanelData pd;
    pd.probe = r.string("probe", std::nullopt);
    pd.file = r.string("file", std::nullopt);
    pd.rel_tol = r.real("rel_tol", std::nullopt, 0.0, 10.0, true);
    pd.why = r.string("why", std::nullopt);
    r.finish();
    if (std::find(s.probes.begin(), s.probes.end(), pd.probe) == s.probes.end())
      throw InputError("study.toml: data.probe = \"" + pd.probe + "\" is not in study.probes");
    s.data.push_back(pd);
  }
  if (s.start_gap > s.start_height)
    throw InputError("study.toml: tiers." + tier + ".start_gap = " + num(s.start_gap) + " m is above study.start_height = " +
                     num(s.start_height) + " m");
  bool base_found = false;
  for (const auto& q : s.points) base_found = base_found || q.name == s.base_point;
  if (!base_found) throw InputError("study.toml: study.base_point = \"" + s.base_point + "\" is not a [[point]] name");
  {  // the fall kinematics use the case's own gravity
    const run::CaseSpec base = run::load_case(s.case_file, {});
    s.g = -base.gravity[1];
    if (!(s.g > 0)) throw InputError(s.case_file + ": panel-study needs gravity pointing down (gravity.g[1] < 0)");
  }
  if (const toml::table* lt = top.table("ladder", false)) {
    io::TableReader r(*lt, "ladder");
    PanelLadder& L = s.ladder;
    L.point = r.string("point", std::nullopt);
    L.dx = r.real_list("dx", std::nullopt, 1e-5, 1.0);
    L.start_gap = r.real("start_gap", std::nullopt, 0.0, 10.0, true);
    L.settled_rel = r.real("settled_rel", std::nullopt, 0.0, 1.0, true);
    L.why = r.string("why", std::nullopt);
    L.start_tier = r.string("start_tier", std::string());
    r.finish();
    bool found = false;
    for (const auto& q : s.points) found = found || q.name == L.point;
    if (!found) throw InputError("study.toml: ladder.point = \"" + L.point + "\" is not a [[point]] name");
    if (L.dx.size() < 2) throw InputError("study.toml: ladder.dx needs at least two spacings (coarse to fine), got " + std::to_string(L.dx.size()));
    for (std::size_t k = 1; k < L.dx.size(); ++k)
      if (!(L.dx[k] < L.dx[k - 1]))
        throw InputError("study.toml: ladder.dx must decrease (coarse to fine): " + num(L.dx[k]) + " m after " + num(L.dx[k - 1]) + " m");
    if (L.start_gap > s.start_height)
      throw InputError("study.toml: ladder.start_gap = " + num(L.start_gap) + " m is above study.start_height = " + num(s.start_height) + " m");
    if (!L.start_tier.empty() && !s.toml["tiers"][L.start_tier].is_table()) {
      std::string names;
      for (const auto& [k, v] : *s.toml["tiers"].as_table()) names += (names.empty() ? "" : ", ") + std::string(k.str());
      throw InputError("study.toml: ladder.start_tier = \"" + L.start_tier + "\" is not a tier of the study (one of: " + names + ")");
    }
    if (!L.start_tier.empty()) {  // (after the checks above: L.point is a point, L.dx not empty) that tier must run the point at the finest rung's spacing: the start alone differs
      PanelStudy t = s;
      t.tier_set = io::TableReader(*s.toml["tiers"][L.start_tier].as_table(), "tiers." + L.start_tier).strings("set", {}, {});
      const PanelPoint* lp = nullptr;
      for (const auto& q : s.points)
        if (q.name == L.point) lp = &q;
      const double tdx = run::load_case(s.case_file, t.overrides(*lp)).run.dx;
      if (std::fabs(tdx - L.dx.back()) > 1e-9 * L.dx.back())
        throw InputError("study.toml: ladder.start_tier = \"" + L.start_tier + "\" runs " + L.point + " at dx = " + harness::fmt(tdx, 6) +
                         " m, not at the finest rung's " + harness::fmt(L.dx.back(), 6) + " m (ladder.dx): the comparison is of the start alone");
    }
    s.has_ladder = true;
  }
  if (const toml::table* ct = top.table("choices", false)) read_panel_choices(*ct, s);
  top.table("checks", false);  // read by the collect step
  top.finish();
  return s;
}


//! The start: a tier may start the panel lower than the paper, at start_gap, with the speed of a gravity-only fall
//! from start_height, v = sqrt(U^2 + 2 g (start_height - start_gap)); the skipped (v - U)/g is added to the clock, so
//! every time reported is on the paper's (t_paper = t_run + t_skip). Each run ends after_contact_fall / U after the
//! gravity-only contact (sqrt(U^2 + 2 g start_height) - U) / g: the same fall past contact at every velocity.
double PanelStudy::start_velocity(const PanelPoint& p) const {
  return std::sqrt(p.U * p.U + 2.0 * g * (start_height - start_gap));
}
double PanelStudy::skipped_time(const PanelPoint& p) const { return (start_velocity(p) - p.U) / g; }
double PanelStudy::expected_contact(const PanelPoint& p) const {
  return (std::sqrt(p.U * p.U + 2.0 * g * start_height) - p.U) / g;
}

std::vector<std::string> PanelStudy::overrides(const PanelPoint& p) const {
  std::vector<std::string> ov = tier_set;
  ov.push_back("geometry.gap=" + num(start_gap));
  ov.push_back("geometry.deadrise_deg=" + num(p.deadrise));
  ov.push_back("body.0.velocity=[0.0, " + num(-start_velocity(p)) + "]");
  ov.push_back("run.t_end=" + num(expected_contact(p) - skipped_time(p) + after_contact / p.U));
  ov.insert(ov.end(), p.set.begin(), p.set.end());
  return ov;
}

//! "dx<mm>mm" with as few digits as name the spacing (0.004 -> dx4mm, 0.0025 -> dx2.5mm).
static std::string rung_tier(double dx) {
  char b[32];
  std::snprintf(b, sizeof b, "dx%.6gmm", 1e3 * dx);
  return b;
}

PanelStudy rung_study(const PanelStudy& s, double dx) {
  PanelStudy r = s;
  r.tier = rung_tier(dx);
  r.tier_set = {"run.dx=" + num(dx)};
  r.start_gap = s.ladder.start_gap;
  r.tier_why = s.ladder.why;
  r.points.clear();
  for (const auto& q : s.points)
    if (q.name == s.ladder.point) r.points.push_back(q);
  r.base_point = s.ladder.point;
  return r;
}

//! One folder per point and tier (OUT/U5.5_d4_paper): a TIER=paper sweep, hours long and resumable, must not
//! overwrite the default tier's runs in the same OUT (make validate keeps both).
fs::path PanelStudy::run_dir(const std::string& out, const PanelPoint& p) const { return fs::path(out) / (p.name + "_" + tier); }

void run_panel_point(const PanelStudy& s, const PanelPoint& p, const std::string& out, const StudyCli& cli) {
  const run::CaseSpec spec = run::load_case(s.case_file, s.overrides(p));
  const std::string hash = io::fnv1a_hex(run::resolved_text(spec));
  const fs::path dir = s.run_dir(out, p);
  validate::mark_used(dir.string());
  if (run::cached_run_status(dir.string(), hash) == "completed") {
    std::cout << "panel-study: " << p.name << " reused (" << dir.string() << ")" << std::endl;
    return;
  }
  const run::RunOptions opt = cli.run_options(dir.string());
  std::cout << "panel-study: running " << p.name << " (U = " << p.U << " m/s, deadrise " << p.deadrise << " deg, dx = " << spec.run.dx
            << " m, start " << s.start_gap << " m above the water at " << s.start_velocity(p) << " m/s)" << std::endl;
  run::run_resumable(spec, opt, "panel-study " + p.name);
  write_run_summary(opt.out_dir);
}

int run_panel_study(const Args& args) {
  const StudyCli cli = parse_study_cli(args, "panel-study", {"--point", "--rung", "--choice"}, {"--list", "--collect", "--ladder", "--choices", "--setup-only", "--record", "--restore"});
  if (cli.help) {
    std::cout << "usage: slamsph panel-study DIR --tier default|paper --out OUT [--list | --point NAME | --collect] [--threads N] [--wall-time S]\n"
                 "  --list     print the study points, one per line\n"
                 "  --point P  run point P only (its own folder OUT/P with run.json; cached by configuration hash)\n"
                 "  --collect  measure every point run so far and evaluate the checks (points not run fail)\n"
                 "  (neither)  run every point, one after another, then collect\n"
                 "  --ladder   the resolution ladder of study.toml [ladder] instead (its point at every ladder.dx, from\n"
                 "             ladder.start_gap; --tier is not used): run the rungs not run yet, then collect them into OUT/ladder;\n"
                 "             with --collect only collect\n"
                 "  --rung DX  run the ladder's rung at spacing DX [m] only (one of ladder.dx; OUT/<point>_dx<mm>mm)\n"
                 "  --choices  the sensitivity to the open choices of study.toml [choices] instead (its point at choices.tier,\n"
                 "             as the case file has it and with each variant's settings): run what has not run, then\n"
                 "             collect into OUT/choices; with --collect only collect; with --list the variants' names\n"
                 "             (none when --tier is not choices.tier)\n"
                 "  --choice V run variant V only (OUT/<point>_<choices.tier>_<V>)\n"
                 "  --record   copy every completed run of this tier (with --ladder: every rung) made with the current\n"
                 "             configuration and solver code from OUT into DIR/records/<folder>/, without its snapshots\n"
                 "  --restore  copy every record of DIR/records with the current configuration and solver code into OUT,\n"
                 "             where OUT has no run of that folder (make validate does this first; docs/user/restart-and-records.md)\n"
                 "  --setup-only  build every point's initial state at this tier (or --point's; with --ladder every rung's,\n"
                 "             with --rung that rung's), take no step, write nothing:\n"
                 "             exit 0 when every point would start, 2 with the set-up error otherwise (--out not needed)\n";
    return 0;
  }
  const std::string &dir = cli.dir, &tier = cli.tier, &out = cli.out;
  const std::string point = cli.values.count("--point") ? cli.values.at("--point") : std::string();
  const bool list = cli.flags.count("--list") > 0, collect = cli.flags.count("--collect") > 0;
  const bool ladder = cli.flags.count("--ladder") > 0;
  const std::string rung = cli.values.count("--rung") ? cli.values.at("--rung") : std::string();
  const bool choices = cli.flags.count("--choices") > 0;
  const std::string choice = cli.values.count("--choice") ? cli.values.at("--choice") : std::string();
  const PanelStudy s = read_panel_study(dir, tier);
  if ((choices || !choice.empty()) && !s.has_choices) throw InputError(dir + "/study.toml has no [choices] table (needed by --choices and --choice)");
  if ((choices || !choice.empty()) && (ladder || !rung.empty() || !point.empty()))
    throw InputError("--choices and --choice go with neither --ladder, --rung nor --point");
  if ((ladder || !rung.empty()) && !s.has_ladder) throw InputError(dir + "/study.toml has no [ladder] table (needed by --ladder and --rung)");
  if ((ladder || !rung.empty()) && (list || !point.empty())) throw InputError("--ladder and --rung go with neither --list nor --point");
  auto unknown_point = [&]() {
    std::string names;
    for (const auto& p : s.points) names += (names.empty() ? "" : ", ") + p.name;
    throw InputError("--point " + point + " is not a point of " + dir + "/study.toml (its points: " + names + ")");
  };
  if (list) {
    if (choices) {
      if (tier == s.choices.tier)
        for (const auto& v : s.choices.variants) std::cout << v.name << "\n";
    } else
      for (const auto& p : s.points) std::cout << p.name << "\n";
    return 0;
  }
  // the variant that --choice names, or an InputError listing them
  auto variant_named = [&]() -> const PanelVariant& {
    std::string names;
    for (const auto& v : s.choices.variants) {
      if (v.name == choice) return v;
      names += (names.empty() ? "" : ", ") + v.name;
    }
    throw InputError("--choice " + choice + " is not a variant of " + dir + "/study.toml (its choices.variant names: " + names + ")");
  };
  // the spacing of the ladder's rung that --rung names (one of ladder.dx), or an InputError listing them
  auto rung_dx = [&]() {
    char* end = nullptr;
    const double dx = std::strtod(rung.c_str(), &end);
    const bool number = end != rung.c_str() && *end == '\0';
    std::string allowed;
    for (double d : s.ladder.dx) {
      if (number && std::fabs(dx - d) <= 1e-9 * d) return d;
      allowed += (allowed.empty() ? "" : ", ") + harness::fmt(d, 6);
    }
    throw InputError("--rung " + rung + " is not allowed (one of study.toml ladder.dx: " + allowed + " m)");
  };
  if (cli.flags.count("--setup-only")) {
    auto check = [&](const PanelStudy& st, const PanelPoint& p, const std::string& what) {
      const std::string built_state = check_setup(run::load_case(st.case_file, st.overrides(p)));
      std::cout << "panel-study " << dir << " " << what << ": " << p.name << " sets up (" << built_state << ")" << std::endl;
    };
    if (choices || !choice.empty()) {  // the choices' variants (or the one --choice names)
      for (const auto& v : s.choices.variants)
        if (choice.empty() || v.name == choice) {
          const PanelStudy r = variant_study(s, v);
          check(r, r.points.front(), "choices variant " + v.name);
        }
      if (!choice.empty()) variant_named();
      return 0;
    }
    if (ladder || !rung.empty()) {  // the ladder's rungs (or the one --rung names)
      for (double d : rung.empty() ? s.ladder.dx : std::vector<double>{rung_dx()}) {
        const PanelStudy r = rung_study(s, d);
        check(r, r.points.front(), "ladder rung " + r.tier);
      }
      return 0;
    }
    int built = 0;
    for (const auto& p : s.points)
      if (point.empty() || p.name == point) check(s, p, "--tier " + tier), ++built;
    if (built == 0) unknown_point();
    return 0;
  }
  if (out.empty()) throw InputError("panel-study needs --out OUT");
  const bool record = cli.flags.count("--record") > 0, restore = cli.flags.count("--restore") > 0;
  if (record || restore) {
    if (record && restore) throw InputError("--record and --restore go one at a time");
    if (choices || !choice.empty()) throw InputError("--record and --restore keep long runs: not --choices or --choice (their runs take minutes at choices.tier)");
    if (collect || !point.empty() || !rung.empty()) throw InputError("--record and --restore act on every point (or with --ladder every rung): no --collect, --point or --rung");
    fs::create_directories(out);
    return record ? record_panel_runs(s, out, ladder) : restore_panel_runs(s, out, ladder);
  }
  fs::create_directories(out);
  if (!choice.empty()) {
    const PanelStudy r = variant_study(s, variant_named());
    run_panel_point(r, r.points.front(), out, cli);
    return 0;
  }
  if (choices) {
    if (!collect) {
      const PanelStudy t = tier == s.choices.tier ? s : read_panel_study(dir, s.choices.tier);
      for (const auto& p : t.points)
        if (p.name == s.choices.point) run_panel_point(t, p, out, cli);
      for (const auto& v : s.choices.variants) {
        const PanelStudy r = variant_study(s, v);
        run_panel_point(r, r.points.front(), out, cli);
      }
    }
    return collect_panel_choices(s, out);
  }
  if (!rung.empty()) {
    const PanelStudy r = rung_study(s, rung_dx());
    run_panel_point(r, r.points.front(), out, cli);
    return 0;
  }
  if (ladder) {
    if (!collect)
      for (double d : s.ladder.dx) {
        const PanelStudy r = rung_study(s, d);
        run_panel_point(r, r.points.front(), out, cli);
      }
    return collect_panel_ladder(s, out);
  }
  if (!point.empty()) {
    for (const auto& p : s.points)
      if (p.name == point) {
        run_panel_point(s, p, out, cli);
        return 0;
      }
    unknown_point();
  }
  if (!collect)
    for (const auto& p : s.points) run_panel_point(s, p, out, cli);
  return collect_panel_study(s, out);
}

}  // namespace sph::app
