#include "apps/nlcwfs/study_point.hpp"

#include "apps/nlcwfs/worker_memory.hpp"
#include "apps/nlcwfs/unwrap_check.hpp"
#include "model/evaluate.hpp"
#include "model/phase_screen.hpp"

namespace nlcwfs::app {

namespace {

// Screen s of a configuration cut from the study's widest screen: the central
// part of the same turbulence, so configurations with different grids are
// still compared on equal screens (a crop of the widest screen is the widest
// screen where the grids are equal).
ScreenStream cropped_stream(ScreenStream st, const SensorOptions& o, const ScreenParams& widest) {
  const SensorSetup setup = st.setup;
  const FftBackend fft = parse_fft_backend(o.fft);
  st.screen = [o, setup, fft, widest](int s, std::uint64_t* seed) {
    *seed = o.screen_seed(s);
    const int fine = setup.grid.n * o.oversample, off = (widest.n - fine) / 2;
    const Image phase = make_phase_screen(widest, *seed).block(off, off, fine, fine);
    return simulate_measurement(setup, o.oversample, phase, fft, o.noise(s));
  };
  return st;
}

}  // namespace

std::vector<PreparedConfig> prepare_configs(const std::vector<StudyConfig>& configs, int threads) {
  std::vector<PreparedConfig> out;
  // One pitch (planes, placement): every screen is cut from the widest one.
  // Several (sampling): each configuration draws its own, as its pitch differs.
  ScreenParams widest = configs.at(0).options.screen_params();
  bool one_pitch = true;
  for (const StudyConfig& c : configs) {
    const ScreenParams sp = c.options.screen_params();
    one_pitch = one_pitch && sp.dx == widest.dx;
    if (sp.n > widest.n) widest.n = sp.n;
  }
  for (const StudyConfig& c : configs) {
    ScreenStream st = simulated_stream(c.options);
    if (one_pitch) st = cropped_stream(std::move(st), c.options, widest);
    PreparedConfig p{std::move(st), c.options.gs()};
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
