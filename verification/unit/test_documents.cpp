//! \file test_documents.cpp
//! \brief The repository's documents speak of the code as it is: no file names a numbered work period (the
//! pattern below; the history is in git and CHANGELOG.md), no HISTORY.md, no reference to the folder beside the
//! repository that a user's clone does not have, every relative link of a Markdown file names a file of the
//! repository, and every case page (validation/*/README.md, verification/*/README.md) has the template's sections.
#define BOOST_TEST_MODULE documents
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "unit/test_support.hpp"

using sph::test::log;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(SLAMSPH_SOURCE_DIR);

//! The repository's text files: sources, scripts, case and study files, documents, report templates (build
//! folders, .git and data files excluded).
std::vector<fs::path> text_files() {
  const std::vector<std::string> ext = {".md", ".hpp", ".cpp", ".toml", ".tex", ".gp", ".cmake", ".txt", ".json", ""};
  std::vector<fs::path> out;
  for (auto it = fs::recursive_directory_iterator(kRoot); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0 || name == "node_modules")) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && std::find(ext.begin(), ext.end(), it->path().extension().string()) != ext.end() &&
        fs::file_size(it->path()) < 2000000)
      out.push_back(it->path());
  }
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string rel(const fs::path& p) { return fs::relative(p, kRoot).string(); }

//! Files whose text matches `re`, each with its first matching line, except the files `exempt` names.
std::vector<std::string> files_matching(const std::regex& re, const std::vector<std::string>& exempt) {
  std::vector<std::string> hits;
  for (const auto& f : text_files()) {
    const std::string r = rel(f);
    bool skip = false;
    for (const auto& e : exempt) skip = skip || r.rfind(e, 0) == 0;
    if (skip) continue;
    std::istringstream in(read(f));
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (std::regex_search(line, re)) {
        hits.push_back(r + ":" + std::to_string(n) + ": " + line.substr(0, 120));
        break;
      }
  }
  return hits;
}

void report(const std::vector<std::string>& hits) {
  for (std::size_t i = 0; i < hits.size() && i < 20; ++i) BOOST_TEST_MESSAGE("  " << hits[i]);
}

}  // namespace

BOOST_AUTO_TEST_CASE(no_numbered_work_period) {
  // the word is spelled in two parts so that this file does not match itself
  const std::regex word(std::string("\\bsess") + "ions?\\b", std::regex::icase);
  // CHANGELOG.md holds the history; docs/status/ is generated and quotes the failed checks it lists
  const auto hits = files_matching(word, {"CHANGELOG.md", "docs/status/"});
  report(hits);
  SPH_CHECK(log().at_most("files naming a work period (the word sess" "ion)", static_cast<double>(hits.size()), 0,
                          "documents, comments, study files and report text say what the code does and what was measured; "
                          "the order of the work is in git and CHANGELOG.md (exempt)"));
}

BOOST_AUTO_TEST_CASE(no_history_file_and_no_outside_reference) {
  int history = 0;
  for (const auto& f : text_files()) history += f.filename() == "HISTORY.md" ? 1 : 0;
  SPH_CHECK(log().at_most("HISTORY.md files", history, 0, "a case's findings that hold are in its README; the rest in git"));
  const auto hits = files_matching(std::regex(std::string("\\.\\./sha") + "red|shared/des" + "ign"), {".ci/", "docs/status/"});
  report(hits);
  SPH_CHECK(log().at_most("files referring to the folder beside the repository", static_cast<double>(hits.size()), 0,
                          "a user's clone has only the repository: the specification is docs/method.md and docs/cases.md"));
}

BOOST_AUTO_TEST_CASE(markdown_links_resolve) {
  const std::regex link(R"(\]\(([^)\s#]+)(#[^)\s]*)?\))");
  std::vector<std::string> broken;
  int links = 0;
  for (const auto& f : text_files()) {
    if (f.extension() != ".md") continue;
    const std::string text = read(f);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
      const std::string target = (*it)[1].str();
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) continue;
      ++links;
      if (!fs::exists(f.parent_path() / target)) broken.push_back(rel(f) + ": " + target);
    }
  }
  report(broken);
  SPH_CHECK(log().at_least("relative links in the Markdown files", links, 1, "the documents link each other"));
  SPH_CHECK(log().at_most("links naming no file", static_cast<double>(broken.size()), 0,
                          "a reader following a link must find the page"));
}

BOOST_AUTO_TEST_CASE(case_pages_follow_the_template) {
  const std::vector<std::string> sections = {"## What it tests and why", "## Set-up and provenance", "## Checks",
                                             "## Current result", "## Findings and known gaps"};
  std::vector<std::string> off;
  int pages = 0;
  for (const char* folder : {"validation", "verification"})
    for (const auto& e : fs::directory_iterator(kRoot / folder)) {
      const std::string name = e.path().filename().string();
      // exact/: the library of exact solutions; studies/, unit/: the sources of the studies and tests
      if (!e.is_directory() || name == "exact" || name == "studies" || name == "unit") continue;
      const fs::path page = e.path() / "README.md";
      if (!fs::exists(page)) {
        off.push_back(rel(e.path()) + ": no README.md");
        continue;
      }
      ++pages;
      const std::string text = read(page);
      std::size_t at = 0;
      for (const auto& s : sections) {
        const std::size_t k = text.find("\n" + s + "\n", at);
        if (k == std::string::npos) {
          off.push_back(rel(page) + ": no \"" + s + "\" after the previous section");
          break;
        }
        at = k + 1;
      }
    }
  report(off);
  SPH_CHECK(log().at_least("case pages", pages, 20, "every validation case and verification study has one"));
  SPH_CHECK(log().at_most("case pages without the template's sections in order", static_cast<double>(off.size()), 0,
                          "one template: what and why, set-up and provenance, checks, current result, findings"));
}
