#include "model/evaluate.hpp"

#include "model/metrics.hpp"
#include "model/pupil.hpp"
#include "model/unwrap.hpp"
#include "model/unwrap_cuts.hpp"

namespace nlcwfs {

Image unwrap_reconstruction(const SensorSetup& setup, const Image& wrapped_phase, Unwrapper unwrapper,
                            int max_cut_length) {
  const Mask pupil = circular_mask(setup.grid, setup.diameter);
  if (unwrapper == Unwrapper::least_squares) return unwrap_weighted(wrapped_phase, pupil);
  CutOptions cuts;
  if (max_cut_length > 0) {
    cuts.cost = CutCost::length;
    cuts.max_length = max_cut_length;
  }
  return unwrap_cuts(wrapped_phase, pupil, cuts);
}

Score score_reconstruction(const SensorSetup& setup, const GsResult& result, const Measurement& truth,
                           Unwrapper unwrapper, int max_cut_length) {
  const Mask pupil = circular_mask(setup.grid, setup.diameter);
  const Mask inner = inner_pupil(setup.grid, setup.diameter);
  const double lambda = setup.grid.wavelength;
  Score s;
  s.unwrapped_phase = unwrap_reconstruction(setup, result.phase, unwrapper, max_cut_length);
  s.rms_wfe_nm = rad_to_nm(rms_piston_removed(s.unwrapped_phase, truth.true_phase, inner), lambda);
  s.rms_wfe_wrapped_nm = rad_to_nm(rms_wrapped_piston_removed(result.phase, truth.true_phase, inner), lambda);
  s.strehl = field_strehl(truth.true_field, result.field, pupil);
  s.iterations = result.iterations;
  s.converged = result.converged;
  s.time_s = result.seconds;
  Image diff = s.unwrapped_phase - truth.true_phase;
  const double piston = inner.select(diff, 0.0).sum() / double(count(inner));
  s.residual_phase = inner.select(diff - piston, 0.0);
  return s;
}

}  // namespace nlcwfs
