// A log-spaced range of distances as the zmap study takes it (docs/usage.md,
// "study zmap"): "A:B:K", K values from A to B (metres) evenly spaced in
// log z, as the paper's maps are. 0 < A <= B, 1 <= K <= 64; K = 1 gives A
// alone and then needs A = B, and A = B needs K = 1 (no repeated values).
#pragma once

#include <string>
#include <vector>

namespace nlcwfs::app {

struct LogRange {
  double lo = 0, hi = 0;
  int count = 0;
  std::vector<double> values() const;  // lo first, hi last, exactly
};

// Throws std::invalid_argument naming `label`, the text and what is allowed.
LogRange parse_log_range(const std::string& label, const std::string& text);

constexpr int kMaxLogRangeCount = 64;

}  // namespace nlcwfs::app
