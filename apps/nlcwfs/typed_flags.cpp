// Typed flags (typed_flags.hpp). Each flag is a CLI11 option whose callback
// gets the text of the last value given (the command line after the config
// file) and converts it here; a throw from the callback leaves CLI11's parse
// and reaches main as bad input (exit 2).
#include "apps/nlcwfs/typed_flags.hpp"

#include <cfloat>
#include <stdexcept>

#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/distance_range.hpp"
#include "apps/nlcwfs/strict_number.hpp"

namespace nlcwfs::app {

std::string Bounds::text() const {
  const bool top = hi >= DBL_MAX, bottom = lo <= -DBL_MAX;
  if (bottom && top) return "a finite number";
  if (top) return std::string("a number ") + (lo_open ? "> " : ">= ") + number_text(lo);
  if (!lo_open) return "a number from " + number_text(lo) + " to " + number_text(hi);
  return "a number > " + number_text(lo) + " and <= " + number_text(hi);
}

namespace {

CLI::Option* typed(CLI::App* c, const std::string& flag, const std::string& help, const char* kind,
                   std::function<void(const std::string&)> convert) {
  CLI::Option* o = c->add_option_function<std::string>(flag, std::move(convert), help);
  o->type_name(kind);
  return o;
}

void refuse_empty(const std::string& flag, const std::string& text, const std::string& what) {
  if (text.empty())
    throw std::invalid_argument(flag_label(flag) + " is empty; allowed: " + what + " (" + flag + " VALUE or " + flag +
                                "=VALUE)");
}

}  // namespace

CLI::Option* add_real(CLI::App* c, const std::string& flag, double& target, const std::string& help, Bounds b) {
  return typed(c, flag, help, kKindNumber, [&target, flag, b](const std::string& text) {
               refuse_empty(flag, text, b.text());
               const double v = parse_real(flag_label(flag), text);
               if (!b.holds(v)) throw std::invalid_argument(flag_label(flag) + " = " + text + ": allowed: " + b.text());
               set_given_text(flag, text);
               target = v;
             })
      ->default_str(number_text(target));
}

CLI::Option* add_integer(CLI::App* c, const std::string& flag, int& target, const std::string& help, int lo, int hi,
                         bool (*ok)(long long), const std::string& allowed) {
  return typed(c, flag, help, kKindInteger, [&target, flag, lo, hi, ok, allowed](const std::string& text) {
               const std::string what =
                   allowed.empty() ? "a decimal integer from " + std::to_string(lo) + " to " + std::to_string(hi)
                                   : allowed;
               refuse_empty(flag, text, what);
               long long v = 0;
               if (!decimal_integer(text, &v) || v < lo || v > hi || (ok && !ok(v)))
                 throw std::invalid_argument(flag_label(flag) + " = " + text + ": allowed: " + what);
               target = static_cast<int>(v);
             })
      ->default_str(std::to_string(target));
}

CLI::Option* add_seed(CLI::App* c, const std::string& flag, std::uint64_t& target, const std::string& help) {
  return typed(c, flag, help, kKindInteger, [&target, flag](const std::string& text) {
               refuse_empty(flag, text, "an integer from 0 to " + std::to_string(kMaxSeed));
               target = static_cast<std::uint64_t>(parse_integer(flag_label(flag), text, 0, kMaxSeed));
             })
      ->default_str(std::to_string(target));
}

CLI::Option* add_text(CLI::App* c, const std::string& flag, std::string& target, const std::string& help) {
  CLI::Option* o = typed(c, flag, help, kKindText, [&target, flag](const std::string& text) {
    refuse_empty(flag, text, "a non-empty value");
    target = text;
  });
  if (!target.empty()) o->default_str(target);
  return o;
}

CLI::Option* add_list(CLI::App* c, const std::string& flag, std::string& target, const std::string& help,
                      Bounds b) {
  CLI::Option* o = typed(c, flag, help, kKindList, [&target, flag, b](const std::string& text) {
    refuse_empty(flag, text, "comma-separated numbers");
    const std::vector<double> values = parse_number_list(flag_label(flag), text);
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!b.holds(values[i]))
        throw std::invalid_argument(flag_label(flag) + " '" + text + "': item " + std::to_string(i + 1) + " = " +
                                    number_text(values[i]) + "; allowed: " + b.text());
    target = text;
  });
  if (!target.empty()) o->default_str(target);
  return o;
}

CLI::Option* add_log_range(CLI::App* c, const std::string& flag, std::string& target, const std::string& help) {
  return typed(c, flag, help, kKindText, [&target, flag](const std::string& text) {
    refuse_empty(flag, text, "A:B:K");
    parse_distance_range(flag_label(flag), text, Spacing::log);
    target = text;
  });
}

}  // namespace nlcwfs::app
