// An evenly spaced range of plane distances as the fiveplane study takes it
// (docs/usage.md, "study fiveplane"): "A:B:K", K values from A to B (metres,
// either sign, as the paper sweeps its extra plane from -250 to 250 km).
// A < B, 2 <= K <= 201; K = 1 gives A alone and then needs A = B.
#pragma once

#include <string>
#include <vector>

namespace nlcwfs::app {

struct LinearRange {
  double lo = 0, hi = 0;
  int count = 0;
  std::vector<double> values() const;  // lo first, hi last, exactly
};

// Throws std::invalid_argument naming `label`, the text and what is allowed.
LinearRange parse_linear_range(const std::string& label, const std::string& text);

constexpr int kMaxLinearRangeCount = 201;

}  // namespace nlcwfs::app
