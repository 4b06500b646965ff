// Scores a reconstruction against the truth with the paper's metrics: RMS
// residual wavefront over the inner 95% of the pupil, piston removed, from
// the unwrapped phase and from the wrapped phase difference; the
// field-estimated Strehl; iterations; time.
// The unwrapper is, by default, least squares with short branch cuts between
// residues (model/unwrap_cuts.hpp; docs/results.md, "Unwrapping": the plain
// least squares weighted by the pupil mask breaks 3 of 100 paper screens at
// K = 1); the plain one stays available.
#pragma once

#include "model/gs.hpp"
#include "model/measurement.hpp"
#include "model/unwrap_cuts.hpp"

namespace nlcwfs {

struct Score {
  double rms_wfe_nm = 0;          // unwrapped (the paper's metric)
  double rms_wfe_wrapped_nm = 0;  // wrapped difference: free of unwrapping errors
  double strehl = 0;
  int iterations = 0;
  bool converged = false;
  double time_s = 0;
  Image unwrapped_phase;          // rad, zero mean over the pupil, 0 outside
  Image residual_phase;           // unwrapped - truth, piston removed over the inner pupil, rad (0 outside)
};

// The unwrapper behind the paper's metric (model/unwrap, model/unwrap_cuts).
enum class Unwrapper { least_squares, branch_cuts };

// The unwrapped phase of a reconstruction as score_reconstruction makes it
// (zero mean over the pupil, 0 outside), for a caller without the truth.
// max_cut_length applies to branch_cuts only (model/unwrap_cuts.hpp): 0, the
// default, prices cuts by the phase (CutCost::phase); L >= 1 by their length,
// cutting up to L loops (CutCost::length, the rule before).
Image unwrap_reconstruction(const SensorSetup& setup, const Image& wrapped_phase,
                            Unwrapper unwrapper = Unwrapper::branch_cuts, int max_cut_length = 0);

Score score_reconstruction(const SensorSetup& setup, const GsResult& result, const Measurement& truth,
                           Unwrapper unwrapper = Unwrapper::branch_cuts,
                           int max_cut_length = 0);

}  // namespace nlcwfs
