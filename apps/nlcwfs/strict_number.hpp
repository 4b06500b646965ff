// Numbers as the user writes them, on the command line or in a config file
// (docs/usage.md, "Numbers"): decimal only, so "0256" is 256 (not octal) and
// "0x8", "1e3" for an integer, "inf" or "nan" are refused; a value that does
// not fit its type, or leaves the range of a double, is refused too, never
// clamped or wrapped. Errors are std::invalid_argument that name the value by
// `label` (a flag, a config key, a header key) and say what is allowed.
#pragma once

#include <string>
#include <vector>

namespace nlcwfs::app {

// A decimal real: [+-]digits[.digits][e[+-]digits] (or .digits). Finite, and
// a non-zero text must not underflow to 0 or to a subnormal.
double parse_real(const std::string& label, const std::string& text);

// Whether `text` is a decimal integer [+-]digits that fits a long long (*v).
bool decimal_integer(const std::string& text, long long* v);

// A decimal integer [+-]digits from lo to hi (inclusive).
long long parse_integer(const std::string& label, const std::string& text, long long lo, long long hi);

// "-47e3,47e3" -> {-47000, 47000}; each item a decimal real as above.
std::vector<double> parse_number_list(const std::string& label, const std::string& text);

// %g of a value for messages: "1e+308", "5.32e-07" (std::to_string would
// print 0.000001 or 300 digits).
std::string number_text(double v);

}  // namespace nlcwfs::app
