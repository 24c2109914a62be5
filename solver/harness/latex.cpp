//! \file latex.cpp
//! \brief LaTeX escaping and check tables for the reports (see latex.hpp).
#include "harness/latex.hpp"

#include <algorithm>
#include <cstring>

namespace sph::harness {

namespace {
struct Symbol {
  const char* utf8;
  const char* tex;
};
constexpr Symbol kSymbols[] = {
    {"α", "$\\alpha$"},  {"β", "$\\beta$"},   {"γ", "$\\gamma$"},  {"δ", "$\\delta$"},   {"ε", "$\\varepsilon$"},
    {"λ", "$\\lambda$"}, {"μ", "$\\mu$"},     {"ρ", "$\\rho$"},    {"σ", "$\\sigma$"},   {"φ", "$\\phi$"},
    {"ω", "$\\omega$"},  {"π", "$\\pi$"},     {"θ", "$\\theta$"},  {"τ", "$\\tau$"},     {"Δ", "$\\Delta$"},
    {"∇", "$\\nabla$"},  {"±", "$\\pm$"},     {"≤", "$\\le$"},     {"≥", "$\\ge$"},      {"≈", "$\\approx$"},
    {"×", "$\\times$"},  {"⊗", "$\\otimes$"}, {"→", "$\\to$"},     {"−", "-"},           {"–", "--"},
    {"—", "---"},        {"²", "$^2$"},       {"³", "$^3$"},       {"√", "$\\surd$"},    {"∫", "$\\int$"},
    {"Σ", "$\\Sigma$"},  {"∞", "$\\infty$"},  {"§", "\\S{}"},      {"·", "$\\cdot$"},    {"≠", "$\\neq$"},
    {"ñ", "\\~n"},       {"°", "$^\\circ$"},  {"µ", "$\\mu$"},     {"…", "\\ldots{}"},   {"’", "'"},
};
}  // namespace

std::string latex_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char ch = static_cast<unsigned char>(text[i]);
    if (ch >= 0x80) {
      bool found = false;
      for (const auto& s : kSymbols) {
        const std::size_t n = std::strlen(s.utf8);
        if (text.compare(i, n, s.utf8) == 0) {
          out += s.tex;
          i += n;
          found = true;
          break;
        }
      }
      if (!found) {  // unknown symbol: skip the whole UTF-8 sequence, mark it
        out += "?";
        ++i;
        while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
      }
      continue;
    }
    switch (ch) {
      case '\\': out += "\\textbackslash{}"; break;
      case '{': out += "\\{"; break;
      case '}': out += "\\}"; break;
      case '$': out += "\\$"; break;
      case '&': out += "\\&"; break;
      case '#': out += "\\#"; break;
      case '^': out += "\\^{}"; break;
      case '_': out += "\\_\\allowbreak{}"; break;
      case '%': out += "\\%"; break;
      case '~': out += "\\~{}"; break;
      case '<': out += "$<$"; break;
      case '>': out += "$>$"; break;
      case '|': out += "$|$"; break;
      case '/': {  // a path (two or more '/' in its word) may break after each '/'; "m/s" may not
        std::size_t a = i, b = i;
        while (a > 0 && text[a - 1] != ' ' && text[a - 1] != '\n') --a;
        while (b < text.size() && text[b] != ' ' && text[b] != '\n') ++b;
        out += std::count(text.begin() + a, text.begin() + b, '/') >= 2 ? "/\\allowbreak{}" : "/";
        break;
      }
      default: out += static_cast<char>(ch);
    }
    ++i;
  }
  return out;
}

std::string checks_table(const std::vector<CheckRecord>& records, bool with_suite) {
  std::string t;
  // the p columns take 0.68 / 0.69 of the text width: the r and l columns and the column gaps take the rest
  // (0.69 / 0.70 ran 4.7 / 0.8 pt past the margin with 7-digit measured values)
  t += with_suite ? "\\begin{longtable}{p{0.11\\textwidth}p{0.18\\textwidth}rp{0.14\\textwidth}lp{0.25\\textwidth}}\n"
                  : "\\begin{longtable}{p{0.22\\textwidth}rp{0.16\\textwidth}lp{0.31\\textwidth}}\n";
  const std::string head = std::string(with_suite ? "\\textbf{suite} & " : "") +
                           "\\textbf{check} & \\textbf{measured} & \\textbf{expected} & \\textbf{verdict} & "
                           "\\textbf{why this bound}\\\\\\hline\n";
  t += "\\hline\n" + head + "\\endhead\n";
  for (const auto& r : records) {
    if (with_suite) t += "\\footnotesize " + latex_escape(r.suite) + " & ";
    t += "\\footnotesize " + latex_escape(r.check) + " & \\footnotesize " + latex_escape(fmt(r.measured, 7)) +
         " & \\footnotesize " + latex_escape(r.expected) + " & " +
         (r.pass ? "\\textcolor{passgreen}{PASS}" : "\\textcolor{red}{\\textbf{FAIL}}") + " & \\footnotesize " +
         latex_escape(r.reason) + "\\\\\n";
  }
  t += "\\hline\n\\end{longtable}\n";
  return t;
}

}  // namespace sph::harness
