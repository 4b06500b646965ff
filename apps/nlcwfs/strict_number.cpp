// Decimal-only number parsing (strict_number.hpp). The syntax is checked by
// hand before strtod / strtoll see the text, because both accept more than a
// user means: hex ("0x8"), "inf", "nan", leading spaces, and strtol with base
// 0 reads "0256" as octal.
#include "apps/nlcwfs/strict_number.hpp"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace nlcwfs::app {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [+-]digits[.digits][e[+-]digits] or [+-].digits[e...]; *nonzero: a digit
// other than 0 appears in the mantissa.
bool decimal_real_syntax(const std::string& t, bool* nonzero) {
  std::size_t i = 0, n = t.size();
  *nonzero = false;
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t digits = 0;
  for (; i < n && is_digit(t[i]); ++i, ++digits) *nonzero = *nonzero || t[i] != '0';
  if (i < n && t[i] == '.') {
    ++i;
    for (; i < n && is_digit(t[i]); ++i, ++digits) *nonzero = *nonzero || t[i] != '0';
  }
  if (digits == 0) return false;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    for (; i < n && is_digit(t[i]); ++i) ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

bool decimal_integer_syntax(const std::string& t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  if (i == t.size()) return false;
  for (; i < t.size(); ++i)
    if (!is_digit(t[i])) return false;
  return true;
}

std::string shown(const std::string& text) { return "'" + text + "'"; }

}  // namespace

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Why `text` is not an allowed real ("" if it is), and its value.
static std::string real_problem(const std::string& text, double* v) {
  bool nonzero = false;
  if (!decimal_real_syntax(text, &nonzero))
    return "not a decimal number; allowed: digits with an optional sign, decimal point and exponent (8, -4.5, "
           "5.32e-07)";
  errno = 0;
  *v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(*v) || (errno == ERANGE && std::fabs(*v) > 1.0))
    return "beyond the range of a double; allowed: |value| <= " + number_text(DBL_MAX);
  if (nonzero && std::fabs(*v) < DBL_MIN)
    return "too close to 0 for a double; allowed: 0 or |value| >= " + number_text(DBL_MIN);
  return "";
}

double parse_real(const std::string& label, const std::string& text) {
  double v = 0;
  const std::string problem = real_problem(text, &v);
  if (!problem.empty()) throw std::invalid_argument(label + " = " + shown(text) + ": " + problem);
  return v;
}

bool decimal_integer(const std::string& text, long long* v) {
  if (!decimal_integer_syntax(text)) return false;
  errno = 0;
  *v = std::strtoll(text.c_str(), nullptr, 10);
  return errno != ERANGE;
}

long long parse_integer(const std::string& label, const std::string& text, long long lo, long long hi) {
  const std::string allowed = "allowed: a decimal integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  long long v = 0;
  if (!decimal_integer_syntax(text))
    throw std::invalid_argument(label + " = " + shown(text) + ": not a decimal integer; " + allowed);
  if (!decimal_integer(text, &v) || v < lo || v > hi) throw std::invalid_argument(label + " = " + text + ": " + allowed);
  return v;
}

std::vector<double> parse_number_list(const std::string& label, const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  for (int item = 1;; ++item) {
    const std::size_t end = text.find(',', start);
    std::string token = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    // Spaces around an item ("1, 2") are harmless; inside one they are not.
    while (!token.empty() && token.front() == ' ') token.erase(0, 1);
    while (!token.empty() && token.back() == ' ') token.pop_back();
    double v = 0;
    const std::string problem = real_problem(token, &v);
    if (!problem.empty())
      throw std::invalid_argument(label + " '" + text + "': item " + std::to_string(item) + " " + shown(token) +
                                  " is " + problem + "; a list is comma-separated");
    out.push_back(v);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace nlcwfs::app
