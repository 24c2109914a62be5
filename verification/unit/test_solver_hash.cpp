//! \file test_solver_hash.cpp
//! \brief The solver hash covers the numerics only (cmake/version.cmake, tools/normalise_source.hpp): on every
//! file it hashes, a comment edited, added or removed and whitespace reflowed keep the normalised text; a
//! one-character code change alters it. End to end: version.cmake run on a copy of solver/ gives the same hash
//! after a comment edit and another after a one-character code change.
#define BOOST_TEST_MODULE solver_hash
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/normalise_source.hpp"
#include "unit/test_support.hpp"

using sph::test::log;
using sph::tools::normalise_source;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

//! The files the solver hash covers (as version.cmake globs them).
std::vector<fs::path> hashed_files() {
  std::vector<fs::path> out;
  const fs::path root = fs::path(SLAMSPH_SOURCE_DIR) / "solver";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = fs::relative(e.path(), root).string();
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".hpp" || ext == ".cpp") && rel.rfind("app/", 0) != 0 && rel.rfind("harness/", 0) != 0)
      out.push_back(e.path());
  }
  return out;
}

//! The first ';' of a code line, found by the text alone (a line that is not a comment or a directive, the ';'
//! before any "//" or quote on it): deleting it is a one-character change of code.
std::size_t first_code_semicolon(const std::string& s) {
  std::size_t start = 0;
  while (start < s.size()) {
    const std::size_t end = std::min(s.find('\n', start), s.size());
    const std::string line = s.substr(start, end - start);
    const std::size_t first = line.find_first_not_of(" \t");
    const std::size_t semi = line.find(';');
    if (first != std::string::npos && line.compare(first, 2, "//") != 0 && line[first] != '#' && semi != std::string::npos &&
        line.substr(0, semi).find("//") == std::string::npos && line.substr(0, semi).find_first_of("\"'") == std::string::npos)
      return start + semi;
    start = end + 1;
  }
  return std::string::npos;
}

std::string run_version_cmake(const fs::path& src, const fs::path& out) {
  const std::string cmd = "cmake -DSRC=" + src.string() + " -DNORMALISE=" + std::string(SLAMSPH_NORMALISE) + " -DOUT=" +
                          (out / "version.hpp").string() + " -DOUT_CPP=" + (out / "version.cpp").string() + " -P " +
                          (fs::path(SLAMSPH_SOURCE_DIR) / "cmake" / "version.cmake").string() + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return "cmake failed";
  const std::string cpp = read(out / "version.cpp");
  const std::size_t k = cpp.find("kSolverHash = \"");
  return k == std::string::npos ? "no hash" : cpp.substr(k + 15, 16);
}

}  // namespace

BOOST_AUTO_TEST_CASE(comments_and_whitespace_do_not_count) {
  const std::string a = "// header\n#include <x>\nint f(int a) { return a + 1; }  //!< doc\n/* block */ int g;\n";
  const std::string b = "// another header, longer\n#include <x>  // why\nint f(int a)\n{\n  return a+1;\n}\nint g;\n";
  SPH_CHECK(log().holds("comment and layout edits keep the token stream", normalise_source(a) == normalise_source(b),
                        "the hash must not see comments or whitespace"));
  SPH_CHECK(log().holds("a one-character code change alters it (+1 -> +2)",
                        normalise_source(a) != normalise_source("#include <x>\nint f(int a) { return a + 2; }\nint g;\n"),
                        "the hash must see every token"));
  SPH_CHECK(log().holds("tokens that would join stay apart ('a - -b' vs 'a -- b', 'int x' vs 'intx')",
                        normalise_source("a - -b; int x;") != normalise_source("a -- b; intx;"),
                        "dropping a space between two characters of one class would merge two tokens"));
  SPH_CHECK(log().holds("'//' inside a string literal is code, not a comment",
                        normalise_source("s = \"a//b\";") != normalise_source("s = \"a\";"),
                        "a literal is kept as written"));
}

BOOST_AUTO_TEST_CASE(every_hashed_file) {
  int comment_ok = 0, code_ok = 0, files = 0;
  for (const auto& p : hashed_files()) {
    const std::string s = read(p);
    const std::string n = normalise_source(s);
    ++files;
    // a comment edit: a word added to the first comment line (or a new comment line at the top), a blank line
    std::string c = s;
    const std::size_t k = c.find("//");
    if (k != std::string::npos) c.insert(c.find('\n', k), " edited");
    c = "// a new comment\n\n" + c;
    if (normalise_source(c) == n) ++comment_ok;
    else BOOST_TEST_MESSAGE("comment edit changed the token stream of " << p);
    const std::size_t semi = first_code_semicolon(s);
    if (semi != std::string::npos) {
      std::string d = s;
      d.erase(semi, 1);
      if (normalise_source(d) != n) ++code_ok;
    } else {
      BOOST_TEST_MESSAGE("no code line with a ';' found in " << p);
    }
  }
  SPH_CHECK(log().at_least("hashed files", files, 40, "solver/ outside app/ and harness/ holds about 60 files"));
  SPH_CHECK(log().near("files whose token stream a comment edit keeps", comment_ok, files, 0, "every file: comments are not numerics"));
  SPH_CHECK(log().near("files whose token stream a one-character code change (a ';' deleted) alters", code_ok, files, 0,
                       "every file: any code change is a change of numerics"));
}

BOOST_AUTO_TEST_CASE(version_cmake_end_to_end) {
  const fs::path tmp = fs::temp_directory_path() / ("slamsph_hash_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp / "out");
  fs::create_directories(tmp / "src");
  fs::copy(fs::path(SLAMSPH_SOURCE_DIR) / "solver", tmp / "src" / "solver", fs::copy_options::recursive);
  const std::string h0 = run_version_cmake(tmp / "src", tmp / "out");
  const fs::path f = tmp / "src" / "solver" / "riemann" / "pvrs.hpp";
  const std::string orig = read(f);
  write(f, "// a comment added at the top\n" + orig + "\n/* and a block at the end */\n");
  const std::string h1 = run_version_cmake(tmp / "src", tmp / "out");
  std::string code = orig;
  code.replace(code.find("2.0 *"), 3, "3.0");
  write(f, code);
  const std::string h2 = run_version_cmake(tmp / "src", tmp / "out");
  fs::remove_all(tmp);
  BOOST_TEST_MESSAGE("solver hash of a copy of solver/: " << h0 << ", comment edited " << h1 << ", 2.0 -> 3.0 " << h2);
  SPH_CHECK(log().holds("version.cmake ran and gave a 16-digit hash", h0.size() == 16 && h0.find_first_not_of("0123456789abcdef") == std::string::npos,
                        "the build stamps the hash through cmake/version.cmake"));
  SPH_CHECK(log().holds("a comment-only change keeps the solver hash", h0 == h1, "records of long runs survive comment edits"));
  SPH_CHECK(log().holds("a one-character code change (2.0 -> 3.0 in pvrs.hpp) alters the solver hash", h2 != h0 && h2.size() == 16,
                        "another numerics must not continue or restore a run"));
}
