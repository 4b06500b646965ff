#include "apps/nlcwfs/distance_range.hpp"

#include <cmath>
#include <stdexcept>

#include "apps/nlcwfs/strict_number.hpp"

namespace nlcwfs::app {

std::vector<double> DistanceRange::values() const {
  std::vector<double> v;
  for (int k = 0; k < count; ++k) {
    const double t = double(k) / (count - 1);
    v.push_back(k == 0           ? lo
                : k == count - 1 ? hi
                : spacing == Spacing::log ? lo * std::pow(hi / lo, t)
                                          : lo + (hi - lo) * t);
  }
  return v;
}

DistanceRange parse_distance_range(const std::string& label, const std::string& text, Spacing spacing) {
  const int max_count = max_range_count(spacing);
  const std::string allowed = std::string("A:B:K with ") +
                              (spacing == Spacing::log ? "0 < A <= B" : "A <= B finite") +
                              " (metres) and K from 1 to " + std::to_string(max_count) +
                              " values (K = 1 only with A = B)";
  auto bad = [&](const std::string& why) {
    return std::invalid_argument(label + " '" + text + "': " + why + "; allowed: " + allowed);
  };
  const std::size_t a = text.find(':'), b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) throw bad("not three fields A:B:K");
  DistanceRange r;
  r.spacing = spacing;
  r.lo = parse_real(label + " A", text.substr(0, a));
  r.hi = parse_real(label + " B", text.substr(a + 1, b - a - 1));
  long long k = 0;
  if (!decimal_integer(text.substr(b + 1), &k)) throw bad("K = '" + text.substr(b + 1) + "' is not a decimal integer");
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) throw bad("A and B must be finite");
  if (spacing == Spacing::log && r.lo <= 0) throw bad("A = " + number_text(r.lo) + " is not > 0");
  if (r.lo > r.hi) throw bad("A = " + number_text(r.lo) + " > B = " + number_text(r.hi));
  if (k < 1 || k > max_count) throw bad("K = " + std::to_string(k) + " is out of range");
  if ((k == 1) != (r.lo == r.hi)) throw bad(k == 1 ? "K = 1 with A != B" : "A = B with K > 1");
  r.count = int(k);
  return r;
}

}  // namespace nlcwfs::app
