// A range of plane distances as the studies take it (docs/usage.md, "study
// zmap" and "study fiveplane"): "A:B:K", K values from A to B (metres), A
// first and B last, exactly. K = 1 gives A alone and then needs A = B, and
// A = B needs K = 1 (no repeated values).
// - log: evenly spaced in log z, as the paper's Z-maps are (zmap's axes):
//   0 < A <= B, K <= 64.
// - linear: evenly spaced in z, either sign, as the paper sweeps its fifth
//   plane from -250 to 250 km (fiveplane's --extra): A <= B finite, K <= 201.
#pragma once

#include <string>
#include <vector>

namespace nlcwfs::app {

enum class Spacing { log, linear };

struct DistanceRange {
  Spacing spacing = Spacing::log;
  double lo = 0, hi = 0;
  int count = 0;
  std::vector<double> values() const;
};

// Throws std::invalid_argument naming `label`, the text and what is allowed.
DistanceRange parse_distance_range(const std::string& label, const std::string& text, Spacing spacing);

constexpr int max_range_count(Spacing s) { return s == Spacing::log ? 64 : 201; }

}  // namespace nlcwfs::app
