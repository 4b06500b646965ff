// Flags with a kind: every value flag of the nlcwfs command is registered
// here, so the command line and config files (config_args.hpp) go through
// the same strict parsing (strict_number.hpp) and the same range checks, and
// a bad value is refused while parsing, named by its flag (or config key).
//
// The kind is kept as the option's CLI11 type name (NUMBER, INT, TEXT, LIST;
// on/off flags have none), which --help shows and expand_config reads to
// refuse a config value of the wrong kind.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace nlcwfs::app {

constexpr const char* kKindNumber = "NUMBER";
constexpr const char* kKindInteger = "INT";
constexpr const char* kKindText = "TEXT";
constexpr const char* kKindList = "LIST";

// The range of a real flag: lo < v (or lo <= v) and v <= hi.
struct Bounds {
  double lo, hi;
  bool lo_open = false;
  static Bounds positive(double hi = 1.7976931348623157e308) { return {0.0, hi, true}; }
  static Bounds at_least(double lo, double hi = 1.7976931348623157e308) { return {lo, hi, false}; }
  static Bounds any() { return {-1.7976931348623157e308, 1.7976931348623157e308, false}; }
  bool holds(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  std::string text() const;  // "a number > 0", "a number from 0 to 0.95"
};

CLI::Option* add_real(CLI::App* c, const std::string& flag, double& target, const std::string& help, Bounds b);

// An integer flag from lo to hi; `ok` (optional) adds a rule such as "even",
// and `allowed` then says in words what is allowed.
CLI::Option* add_integer(CLI::App* c, const std::string& flag, int& target, const std::string& help, int lo, int hi,
                         bool (*ok)(long long) = nullptr, const std::string& allowed = "");

// A seed: 0 to 2^63 - 1 (FITS headers and JSON hold it as a signed 64-bit integer).
CLI::Option* add_seed(CLI::App* c, const std::string& flag, std::uint64_t& target, const std::string& help);

// Text (a file name, a choice): an empty value ("--out=") is refused.
CLI::Option* add_text(CLI::App* c, const std::string& flag, std::string& target, const std::string& help);

// A comma-separated list of numbers, kept as text and checked now: every
// item a decimal number within `b`.
CLI::Option* add_list(CLI::App* c, const std::string& flag, std::string& target, const std::string& help,
                      Bounds b);

// A log-spaced range "A:B:K" (distance_range.hpp), kept as text and checked now;
// an empty target means the flag was not given.
CLI::Option* add_log_range(CLI::App* c, const std::string& flag, std::string& target, const std::string& help);

constexpr long long kMaxSeed = 9223372036854775807LL;

}  // namespace nlcwfs::app
