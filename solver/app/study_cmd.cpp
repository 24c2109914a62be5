//! \file study_cmd.cpp
//! \brief `slamsph study DIR [--list | --unit NAME | --collect | --record | --restore] [--tier T --out OUT ...]`: the
//! one command line of every validation study folder. A folder is a study of one kind, told by its files: a case
//! (case.toml + checks.toml: validate-case), the flat-plate study or an insulation-panel study (study.toml `driver`).
//! --list prints its independent units (runs that can go side by side), --unit runs one, --collect measures what
//! has run and writes the check records; --record/--restore keep and bring back the long runs (panels).
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/panel_study.hpp"
#include "core/error.hpp"

namespace sph::app {

namespace {

namespace fs = std::filesystem;

enum class StudyKind { validation_case, flat_plate, panel };

//! The kind of the folder: case.toml + checks.toml, or study.toml naming its driver ([study] driver).
StudyKind study_kind(const std::string& dir) {
  if (fs::exists(fs::path(dir) / "case.toml") && fs::exists(fs::path(dir) / "checks.toml")) return StudyKind::validation_case;
  const fs::path st = fs::path(dir) / "study.toml";
  if (!fs::exists(st))
    throw InputError("study " + dir + ": neither case.toml with checks.toml nor study.toml is there (a study folder has one of them)");
  toml::table t;
  try {
    t = toml::parse_file(st.string());
  } catch (const toml::parse_error& e) {
    throw InputError(st.string() + ": " + std::string(e.description()));
  }
  const std::string driver = t["study"]["driver"].value_or(std::string());
  if (driver == "panel-study") return StudyKind::panel;
  if (driver == "flat-plate-study") return StudyKind::flat_plate;
  throw InputError(st.string() + ": study.driver = \"" + driver + "\" is not allowed (\"flat-plate-study\", \"panel-study\")");
}

struct StudyArgs {
  std::string dir, mode, unit, tier = "default";
  Args rest;  //!< the options passed on to the driver (--tier, --out, --threads, --wall-time, --quiet)
};

StudyArgs parse(const Args& args) {
  StudyArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    if (s == "--list" || s == "--collect" || s == "--record" || s == "--restore") {
      if (!a.mode.empty()) throw InputError("study: " + a.mode + " and " + s + " exclude each other");
      a.mode = s;
    } else if (s == "--unit") {
      if (i + 1 >= args.size()) throw InputError("study: --unit needs a value (a name of --list)");
      if (!a.mode.empty()) throw InputError("study: " + a.mode + " and --unit exclude each other");
      a.mode = s;
      a.unit = args[++i];
    } else if (a.dir.empty() && !s.empty() && s[0] != '-') {
      a.dir = s;
    } else {
      a.rest.push_back(s);
      if (s == "--tier" && i + 1 < args.size()) a.tier = args[i + 1];
      if (s != "--quiet" && i + 1 < args.size()) a.rest.push_back(args[++i]);
    }
  }
  if (a.dir.empty()) throw InputError("study: missing DIR (a folder of validation/)");
  if (a.mode.empty()) throw InputError("study: one of --list, --unit NAME, --collect, --record, --restore is needed");
  return a;
}

Args with(const StudyArgs& a, std::initializer_list<std::string> extra) {
  Args out{a.dir};
  out.insert(out.end(), a.rest.begin(), a.rest.end());
  out.insert(out.end(), extra);
  return out;
}

//! A study of one unit (a case, the flat-plate study): the unit runs and measures; nothing else to collect.
int single_unit(const StudyArgs& a, const std::string& name, int (*driver)(const Args&)) {
  if (a.mode == "--list") {
    std::cout << name << "\n";
    return 0;
  }
  if (a.mode == "--unit") {
    if (a.unit != name) throw InputError("study " + a.dir + ": --unit " + a.unit + " is not a unit of it (its one unit: " + name + ")");
    return driver(with(a, {}));
  }
  return 0;  // --collect: its unit wrote the check records; --record, --restore: it keeps no records
}

//! A panel study's units at a tier: its points, and its open-choice variants at the tier of [choices].
std::vector<std::string> panel_units(const std::string& dir, const std::string& tier) {
  const PanelStudy s = read_panel_study(dir, tier);
  std::vector<std::string> out;
  for (const auto& p : s.points) out.push_back(p.name);
  if (s.has_choices && s.choices.tier == tier)
    for (const auto& v : s.choices.variants) out.push_back("choice:" + v.name);
  return out;
}

int panel(const StudyArgs& a) {
  const std::vector<std::string> units = panel_units(a.dir, a.tier);
  if (a.mode == "--list") {
    for (const auto& u : units) std::cout << u << "\n";
    return 0;
  }
  if (a.mode == "--unit" && std::find(units.begin(), units.end(), a.unit) == units.end()) {
    std::string names;
    for (const auto& u : units) names += (names.empty() ? "" : ", ") + u;
    throw InputError("study " + a.dir + ": --unit " + a.unit + " is not a unit of it at tier " + a.tier + " (its units: " + names + ")");
  }
  if (a.mode == "--unit")
    return a.unit.rfind("choice:", 0) == 0 ? run_panel_study(with(a, {"--choice", a.unit.substr(7)}))
                                           : run_panel_study(with(a, {"--point", a.unit}));
  if (a.mode == "--collect" || a.mode == "--record") return run_panel_study(with(a, {a.mode}));
  // --restore: the records of this tier, of the paper tier (shown beside any tier) and of the ladder
  int rc = run_panel_study(with(a, {"--restore"}));
  if (a.tier != "paper") {
    StudyArgs p = a;
    for (std::size_t i = 0; i + 1 < p.rest.size(); ++i)
      if (p.rest[i] == "--tier") p.rest[i + 1] = "paper";
    rc = std::max(rc, run_panel_study(with(p, {"--restore"})));
  }
  if (read_panel_study(a.dir, a.tier).has_ladder) rc = std::max(rc, run_panel_study(with(a, {"--ladder", "--restore"})));
  return rc;
}

}  // namespace

int run_study(const Args& args) {
  if (!args.empty() && args[0] == "--help") {
    std::cout << "usage: slamsph study DIR [--list | --unit NAME | --collect | --record | --restore] [--tier default|paper]\n"
                 "                     [--out OUT] [--threads N] [--wall-time S] [--quiet]\n"
                 "  --list     the study's units, one per line (independent runs: a case, the flat-plate study, a panel point,\n"
                 "             a panel's open-choice variant as choice:NAME)\n"
                 "  --unit U   run unit U (cached by configuration hash in its own folder under OUT)\n"
                 "  --collect  measure the units run so far and write the check records\n"
                 "  --record   keep the completed long runs in DIR/records; --restore: bring them back into OUT\n";
    return 0;
  }
  const StudyArgs a = parse(args);
  switch (study_kind(a.dir)) {
    case StudyKind::validation_case: return single_unit(a, "case", run_validate_case);
    case StudyKind::flat_plate: return single_unit(a, "study", run_flat_plate_study);
    case StudyKind::panel: return panel(a);
  }
  return 2;
}

}  // namespace sph::app
