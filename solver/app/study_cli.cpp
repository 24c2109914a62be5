//! \file study_cli.cpp
//! \brief The validation drivers' command line (see study_cli.hpp).
#include "app/study_cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"

namespace sph::app {

int parse_threads(const std::string& v) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0' || n < 1 || n > 1024)
    throw InputError("--threads " + v + " is not allowed (an integer from 1 to 1024)");
  return static_cast<int>(n);
}

double parse_wall_time(const std::string& v) {
  int h = 0, m = 0, sec = 0;
  char tail = 0;
  double seconds = -1;
  if (std::sscanf(v.c_str(), "%d:%d:%d%c", &h, &m, &sec, &tail) == 3 && h >= 0 && m >= 0 && m < 60 && sec >= 0 && sec < 60)
    seconds = 3600.0 * h + 60.0 * m + sec;
  else {
    char* end = nullptr;
    seconds = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') seconds = -1;
  }
  if (!(seconds > 0) || !std::isfinite(seconds)) throw InputError("--wall-time " + v + " is not allowed (seconds > 0, or HH:MM:SS)");
  return seconds;
}

StudyCli parse_study_cli(const Args& args, const std::string& command, const std::vector<std::string>& value_options,
                         const std::vector<std::string>& flag_options) {
  StudyCli c;
  auto known = [](const std::vector<std::string>& list, const std::string& a) { return std::find(list.begin(), list.end(), a) != list.end(); };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] {
      if (i + 1 >= args.size()) throw InputError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      c.help = true;
      return c;
    } else if (a == "--out" || a == "-o") c.out = value();
    else if (a == "--tier") c.tier = value();
    else if (a == "--threads") c.threads = parse_threads(value());
    else if (a == "--wall-time") c.wall_time = parse_wall_time(value());
    else if (a == "--quiet" || a == "-q") c.quiet = true;
    else if (known(value_options, a)) c.values[a] = value();
    else if (known(flag_options, a)) c.flags.insert(a);
    else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "' (see slamsph " + command + " --help)");
    else if (c.dir.empty()) c.dir = a;
    else throw InputError("unexpected argument '" + a + "'");
  }
  if (c.dir.empty()) throw InputError("slamsph " + command + " needs the case folder DIR (see --help)");
  if (c.tier != "default" && c.tier != "paper") throw InputError("--tier " + c.tier + " is not allowed (default|paper)");
  return c;
}

run::RunOptions StudyCli::run_options(const std::string& out_dir) const {
  run::RunOptions opt;
  opt.out_dir = out_dir;
  opt.threads = threads;
  opt.quiet = true;
  if (wall_time > 0.0) {
    const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    opt.wall_time = std::max(1e-3, wall_time - used);  // a run started past the deadline stops after its first step
  }
  return opt;
}

}  // namespace sph::app
