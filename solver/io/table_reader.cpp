//! \file table_reader.cpp
//! \brief Typed TOML reading with unknown-key rejection and --set overrides (see table_reader.hpp).
#include "io/table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"

namespace sph::io {

namespace {
std::string show(const toml::node& n) {
  std::ostringstream s;
  n.visit([&](auto&& v) { s << v; });
  std::string out = s.str();
  if (out.size() > 60) out = out.substr(0, 57) + "...";
  return out;
}
std::string num(Real v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

TableReader::TableReader(const toml::table& table, std::string prefix, KeyLog* log)
    : table_(table), prefix_(std::move(prefix)), log_(log) {}

void TableReader::note(const std::string& key, std::string type, std::string fallback, std::string allowed) {
  if (log_ != nullptr) log_->push_back({path(key), std::move(type), std::move(fallback), std::move(allowed)});
}

namespace {
std::string interval(Real lo, Real hi, bool lo_open) { return (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + "]"; }
std::string names(const std::vector<std::string>& allowed) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  return list;
}
std::string numbers(const std::vector<Real>& v) {
  std::string list;
  for (Real x : v) list += (list.empty() ? "" : ", ") + num(x);
  return "[" + list + "]";
}
}  // namespace

bool TableReader::has(const std::string& key) const { return table_.contains(key); }

const toml::node* TableReader::get(const std::string& key) {
  read_.insert(key);
  return table_.get(key);
}

Real TableReader::real(const std::string& key, std::optional<Real> fallback, Real lo, Real hi, bool lo_open) {
  note(key, "number", fallback ? num(*fallback) : "required", interval(lo, hi, lo_open));
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (!fallback) throw InputError(path(key) + " is missing (a number in " + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + "] is required)");
    return *fallback;
  }
  Real v;
  if (auto d = n->as_floating_point()) v = d->get();
  else if (auto i = n->as_integer()) v = static_cast<Real>(i->get());
  else throw InputError(path(key) + " = " + show(*n) + " is not a number");
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok)
    throw InputError(path(key) + " = " + num(v) + " is out of range (allowed: " + (lo_open ? "(" : "[") + num(lo) +
                     ", " + num(hi) + "])");
  return v;
}

long TableReader::integer(const std::string& key, std::optional<long> fallback, long lo, long hi) {
  note(key, "integer", fallback ? std::to_string(*fallback) : "required", "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (!fallback) throw InputError(path(key) + " is missing (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "])");
    return *fallback;
  }
  auto i = n->as_integer();
  if (!i) throw InputError(path(key) + " = " + show(*n) + " is not an integer");
  const long v = static_cast<long>(i->get());
  if (v < lo || v > hi)
    throw InputError(path(key) + " = " + std::to_string(v) + " is out of range (allowed: [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "])");
  return v;
}

bool TableReader::boolean(const std::string& key, std::optional<bool> fallback) {
  note(key, "boolean", fallback ? (*fallback ? "true" : "false") : "required", "true, false");
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (!fallback) throw InputError(path(key) + " is missing (true or false)");
    return *fallback;
  }
  auto b = n->as_boolean();
  if (!b) throw InputError(path(key) + " = " + show(*n) + " is not a boolean (true or false)");
  return b->get();
}

std::string TableReader::string(const std::string& key, std::optional<std::string> fallback) {
  note(key, "string", fallback ? "\"" + *fallback + "\"" : "required", "");
  return read_string(key, fallback);
}

std::string TableReader::read_string(const std::string& key, const std::optional<std::string>& fallback) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (!fallback) throw InputError(path(key) + " is missing (a string)");
    return *fallback;
  }
  auto s = n->as_string();
  if (!s) throw InputError(path(key) + " = " + show(*n) + " is not a string");
  return s->get();
}

std::string TableReader::choice(const std::string& key, std::optional<std::string> fallback,
                                const std::vector<std::string>& allowed) {
  note(key, "string", fallback ? "\"" + *fallback + "\"" : "required", names(allowed));
  const std::string v = read_string(key, fallback);
  for (const auto& a : allowed)
    if (v == a) return v;
  throw InputError(path(key) + " = \"" + v + "\" is not allowed (one of " + names(allowed) + ")");
}

namespace {
constexpr std::size_t kAnyLength = static_cast<std::size_t>(-1);
}  // namespace

std::vector<Real> TableReader::reals(const std::string& key, std::optional<std::vector<Real>> fallback, std::size_t n,
                                     Real lo, Real hi) {
  note(key, n == kAnyLength ? "array of numbers" : "array of " + std::to_string(n) + " numbers", fallback ? numbers(*fallback) : "required",
       "each in " + interval(lo, hi, false));
  const toml::node* node = get(key);
  if (node == nullptr) {
    if (!fallback)
      throw InputError(path(key) + " is missing (an array of " + (n == kAnyLength ? std::string() : std::to_string(n) + " ") +
                       "numbers)");
    return *fallback;
  }
  auto arr = node->as_array();
  if (!arr || (n != kAnyLength && arr->size() != n))
    throw InputError(path(key) + " = " + show(*node) + " must be an array of " +
                     (n == kAnyLength ? std::string() : std::to_string(n) + " ") + "numbers");
  std::vector<Real> out;
  for (const auto& e : *arr) {
    Real v;
    if (auto d = e.as_floating_point()) v = d->get();
    else if (auto i = e.as_integer()) v = static_cast<Real>(i->get());
    else throw InputError(path(key) + " = " + show(*node) + " must hold numbers only");
    if (!std::isfinite(v) || v < lo || v > hi)
      throw InputError(path(key) + " has the element " + num(v) + ", out of range (allowed: [" + num(lo) + ", " + num(hi) + "])");
    out.push_back(v);
  }
  return out;
}

std::vector<Real> TableReader::real_list(const std::string& key, std::optional<std::vector<Real>> fallback, Real lo, Real hi) {
  return reals(key, std::move(fallback), kAnyLength, lo, hi);
}

std::vector<std::string> TableReader::strings(const std::string& key, const std::vector<std::string>& fallback,
                                             const std::vector<std::string>& allowed) {
  std::string given;
  for (const auto& f : fallback) given += (given.empty() ? "\"" : ", \"") + f + "\"";
  note(key, "array of strings", "[" + given + "]", allowed.empty() ? "any" : "each one of " + names(allowed));
  const toml::node* node = get(key);
  if (node == nullptr) return fallback;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  if (allowed.empty()) list = "any string";
  auto arr = node->as_array();
  if (!arr) throw InputError(path(key) + " = " + show(*node) + " must be an array of names (from " + list + ")");
  std::vector<std::string> out;
  for (const auto& e : *arr) {
    const auto v = e.value<std::string>();
    if (!v || (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *v) == allowed.end()))
      throw InputError(path(key) + " = " + show(*node) + ": every entry must be one of " + list);
    out.push_back(*v);
  }
  return out;
}

const toml::table* TableReader::table(const std::string& key, bool required) {
  note(key, "table", required ? "required" : "optional", "");
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required) throw InputError("[" + path(key) + "] is missing");
    return nullptr;
  }
  auto t = n->as_table();
  if (!t) throw InputError(path(key) + " must be a table ([" + path(key) + "])");
  return t;
}

std::vector<const toml::table*> TableReader::tables(const std::string& key) {
  note(key, "array of tables", "none", "");
  std::vector<const toml::table*> out;
  const toml::node* n = get(key);
  if (n == nullptr) return out;
  auto arr = n->as_array();
  if (!arr) throw InputError(path(key) + " must be an array of tables ([[" + path(key) + "]])");
  for (const auto& e : *arr) {
    auto t = e.as_table();
    if (!t) throw InputError(path(key) + " must be an array of tables ([[" + path(key) + "]])");
    out.push_back(t);
  }
  return out;
}

void TableReader::finish() const {
  std::string unknown;
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (!read_.count(key)) unknown += (unknown.empty() ? "" : ", ") + path(key);
  }
  if (!unknown.empty()) throw InputError("unknown key(s): " + unknown + " (check the spelling; see the case README)");
}

void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key=value (e.g. run.dx=1e-3)");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw InputError("--set " + assignment + ": empty component in the key '" + key + "'");
    parts.push_back(p);
  }
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (n == nullptr) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    if (auto arr = n->as_array()) {  // [[phase]]: next part is an index or a name
      if (i + 2 >= parts.size()) throw InputError("--set " + key + ": '" + parts[i] + "' is an array of tables; name an element");
      toml::table* found = nullptr;
      const std::string& sel = parts[++i];
      for (std::size_t k = 0; k < arr->size(); ++k) {
        auto et = (*arr)[k].as_table();
        if (!et) continue;
        const auto name = et->get_as<std::string>("name");
        if (std::to_string(k) == sel || (name && name->get() == sel)) found = et;
      }
      if (found == nullptr) throw InputError("--set " + key + ": no element '" + sel + "' in " + parts[i - 1]);
      t = found;
      continue;
    }
    t = n->as_table();
    if (t == nullptr) throw InputError("--set " + key + ": '" + parts[i] + "' is not a table");
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", text}};  // a bare word: a string
  }
  t->insert_or_assign(parts.back(), *parsed.get("v"));
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace sph::io
