// A screen whose unwrapped residual is worse than its wrapped one by more
// than 2 nm + 10%: the unwrapping, not the loop, failed it (docs/usage.md,
// "JSON output"; the two scores are model/evaluate.hpp's). Counted by
// metrics.json and by the studies.
#pragma once

#include "model/evaluate.hpp"

namespace nlcwfs::app {

inline bool unwrap_failed(const Score& s) { return s.rms_wfe_nm - s.rms_wfe_wrapped_nm > 2.0 + 0.1 * s.rms_wfe_wrapped_nm; }

}  // namespace nlcwfs::app
