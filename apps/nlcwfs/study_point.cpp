#include "apps/nlcwfs/study_point.hpp"

#include "apps/nlcwfs/worker_memory.hpp"
#include "apps/nlcwfs/unwrap_check.hpp"
#include "model/evaluate.hpp"

namespace nlcwfs::app {

std::vector<PreparedConfig> prepare_configs(const std::vector<StudyConfig>& configs, int threads) {
  std::vector<PreparedConfig> out;
  for (const StudyConfig& c : configs) {
    PreparedConfig p{simulated_stream(c.options), c.options.gs()};
    check_workers_memory(p.stream.setup, c.options.oversample, true, threads);
    out.push_back(std::move(p));
  }
  return out;
}

PointResult PointRunner::run(const std::vector<PreparedConfig>& configs, int config, int screen) {
  const PreparedConfig& c = configs[std::size_t(config)];
  if (config != config_) {
    gs_.reset();  // one grid's buffers at a time
    gs_ = std::make_unique<GsReconstructor>(c.stream.setup, c.gs);
    config_ = config;
  }
  PointResult p;
  const Measurement m = c.stream.screen(screen, &p.seed);
  const GsResult r = gs_->run(m.intensities, nullptr, &m.true_phase);
  const Score s = score_reconstruction(c.stream.setup, r, m);
  p.rms_wfe_nm = s.rms_wfe_nm;
  p.rms_wfe_wrapped_nm = s.rms_wfe_wrapped_nm;
  p.strehl = s.strehl;
  p.iterations = r.iterations;
  p.converged = r.converged;
  p.unwrap_failed = unwrap_failed(s);
  p.negative_pixels = r.negative_pixels;
  p.time_s = r.seconds;
  return p;
}

}  // namespace nlcwfs::app
