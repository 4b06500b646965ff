// nlcwfs cosim: simulated screens of a sensor configuration through the RTL
// loop (rtl/nlcwfs_top.sv, Verilated; testbench/cosim/) and through the C
// model (hls/), on the same tables and detector words. Prints whether every
// output word, metric and status word is equal (the first difference if
// not), the cycles per loop against the bound 2 (P + 1) N^2, the loops, the
// cycles and time of a frame at an assumed 250 MHz clock, and the residual
// WFE of the RTL's phase and of the C model's against the truth. --json keys:
// pupil_amplitude, relax, variant_units (the top with the GS variant units),
// bit_exact, first_difference, cycles_per_iteration,
// bound_cycles_per_iteration, ratio_to_bound, cycles_per_frame, iterations,
// frame_time_ms_at_250mhz, rms_wfe_nm, fixed_rms_wfe_nm, per_screen, lanes,
// frame_latency_us (last input word to last phase word at 250 MHz: the RTL's
// frame counter less the P N^2 / L input beats; docs/architecture.md, "Lanes").
// --trace FILE.fst writes the waveform of the first screen's run; --lanes L
// runs the RTL top with L lanes (refused, naming the built ones, if none is
// built for that N and L), against the C model at L lanes. --overlap runs
// the top with the passes overlapped (docs/architecture.md, "Overlapped
// passes"; built at N = 32 for 1 and 4 lanes, with the GS variant units),
// against the C model with them overlapped; the key overlap says which.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/io/atomic_file.hpp"
#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/engine.hpp"
#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "hls/host/host.hpp"
#include "hls/host/host_run.hpp"
#include "model/evaluate.hpp"
#include "model/sensor.hpp"

#ifdef NLCWFS_HAVE_VERILATOR
#include "cosim.hpp"
#endif

namespace nlcwfs::app {
namespace {

using nlohmann::json;

constexpr double kAssumedClockHz = 250e6;

struct CosimOptions {
  SensorOptions sensor;
  OutputOptions out;
  std::string trace;
  double stall_in = 0.0, stall_out = 0.0;
  int lanes = 1;
  bool overlap = false;
};

#ifdef NLCWFS_HAVE_VERILATOR

void check_probability(const char* flag, double p) {
  if (!(p >= 0.0 && p <= 0.95)) {
    std::ostringstream s;
    s << flag << " = " << p << ": a probability of a stalled cycle, allowed 0..0.95";
    throw std::invalid_argument(s.str());
  }
}

// The phase words scored like the other engines: unwrapped, inner 95% of the
// pupil, piston removed, against the truth (model/evaluate.hpp). The field of
// the estimate is the pupil amplitude with that phase (the RTL outputs phase
// only), so the Strehl here is the phase's.
Score score_words(const SensorSetup& setup, const std::vector<std::uint16_t>& words, const Measurement& truth,
                  int iterations) {
  GsResult r;
  r.phase = hls::phase_from_words(setup, words);
  r.field = pupil_field(setup, r.phase);
  r.iterations = iterations;
  return score_reconstruction(setup, r, truth);
}

void run_cosim(const CosimOptions& o) {
  check_probability("--stall-in", o.stall_in);
  check_probability("--stall-out", o.stall_out);
  const SensorSetup setup = o.sensor.setup();
  const GsConfig gs = o.sensor.gs();
  check_kernel_method(gs, "cosim");
  const int n = setup.grid.n;
  if (!cosim::rtl_built_for(n)) {
    std::string sizes;
    for (int s : cosim::rtl_sizes()) sizes += (sizes.empty() ? "" : ", ") + std::to_string(s);
    throw std::invalid_argument("cosim: grid n = " + std::to_string(n) + ": the RTL is built for n = " + sizes +
                                " (--n, or a design that gives one of them)");
  }
  const std::vector<int> built_lanes = o.overlap ? cosim::rtl_overlap_lanes(n) : cosim::rtl_lanes(n);
  if (std::find(built_lanes.begin(), built_lanes.end(), o.lanes) == built_lanes.end()) {
    std::string lanes;
    for (int l : built_lanes) lanes += (lanes.empty() ? "" : ", ") + std::to_string(l);
    throw std::invalid_argument("cosim: --lanes " + std::to_string(o.lanes) + (o.overlap ? " --overlap" : "") +
                                ": the RTL at n = " + std::to_string(n) +
                                (lanes.empty() ? std::string(" has no such top") : " is built for lanes " + lanes));
  }
  // The GS variants of the config (by default the pupil amplitude reset and
  // the relaxed replacement) go into the kernel config; the RTL top and the
  // C model instance are the ones with the variant units wherever the config
  // needs them, and at N = 128 always (that top has them).
  const hls::TableWords tables = hls::host_tables(setup, gs, hls::FixedWidths());
  // (The overlapped tops have the variant units.)
  const bool variant_units = o.overlap || cosim::rtl_variant_units(n, tables.config.variant_in_use());
  const Simulation sim = simulate_screens(o.sensor);

  json per_screen = json::array();
  bool all_exact = true;
  std::string first_difference;
  double sum_it = 0, sum_rtl = 0, sum_fix = 0, sum_frame = 0, sum_latency = 0;
  // Input beats of a frame: the latency runs from the last of them.
  const std::uint64_t in_beats = std::uint64_t(setup.planes.size()) * std::uint64_t(n) * n / std::uint64_t(o.lanes);
  std::uint64_t iteration_cycles = 0;
  double bound = 0;
  for (std::size_t s = 0; s < sim.screens.size(); ++s) {
    const Measurement& m = sim.screens[s];
    long clamped = 0;
    const std::vector<std::uint16_t> words =
        hls::to_detector_words(setup, m.intensities, hls::auto_gain(setup, m.intensities), &clamped);
    const cosim::ModelResult c = cosim::run_c_model(tables, words, variant_units, o.lanes, o.overlap);
    cosim::RtlOptions opt;
    opt.variant_units = variant_units;
    opt.lanes = o.lanes;
    opt.overlap = o.overlap;
    opt.stall_in = o.stall_in;
    opt.stall_out = o.stall_out;
    opt.seed = sim.seeds[s];
    // The waveform is written whole or not at all: to a temporary name,
    // renamed when the run has finished.
    std::unique_ptr<io::AtomicFile> trace_file;
    if (s == 0 && !o.trace.empty()) {
      trace_file = std::make_unique<io::AtomicFile>(o.trace);
      opt.trace_fst = trace_file->temp_path();
    }
    // The C model's frame is the cycle count to expect (the budget is larger).
    auto progress = std::make_shared<Progress>("cosim screen " + std::to_string(s + 1) + "/" +
                                                   std::to_string(sim.screens.size()) + ": RTL cycle",
                                               static_cast<int>(c.frame));
    opt.progress = [progress](std::uint64_t done, std::uint64_t) { progress->advance_to(static_cast<int>(done)); };
    const cosim::RtlResult r = cosim::run_rtl(tables, words, opt);
    progress.reset();
    if (trace_file) trace_file->commit();
    const cosim::Comparison cmp = cosim::compare(c, r);
    if (!cmp.bit_exact && all_exact) first_difference = "screen seed " + std::to_string(sim.seeds[s]) + ": " +
                                                        cmp.first_difference;
    all_exact = all_exact && cmp.bit_exact;
    const hls::Status st = hls::Status::unpack(r.status);
    const Score rtl = score_words(setup, r.phase, m, st.iterations);
    const Score fix = score_words(setup, c.phase, m, hls::Status::unpack(c.status).iterations);
    iteration_cycles = r.cycles.iteration_last;
    bound = c.bound_iteration;
    sum_it += st.iterations;
    sum_rtl += rtl.rms_wfe_nm;
    sum_fix += fix.rms_wfe_nm;
    sum_frame += static_cast<double>(r.cycles.frame);
    const std::uint64_t latency = r.cycles.frame > in_beats ? r.cycles.frame - in_beats : 0;
    sum_latency += static_cast<double>(latency);
    per_screen.push_back({{"seed", sim.seeds[s]},
                          {"bit_exact", cmp.bit_exact},
                          {"first_difference", cmp.first_difference},
                          {"iterations", st.iterations},
                          {"converged", st.converged},
                          {"saturations", st.saturations},
                          {"detector_saturations", clamped},
                          {"status", r.status},
                          {"cycles_per_frame", r.cycles.frame},
                          {"cycles_model_frame", c.model_frame},
                          {"cycles_latency", latency},
                          {"cycles_model_latency", c.model_latency},
                          {"cycles_load", r.cycles.load},
                          {"cycles_pass", r.cycles.pass_last},
                          {"cycles_unload", r.cycles.unload},
                          {"rms_wfe_nm", rtl.rms_wfe_nm},
                          {"fixed_rms_wfe_nm", fix.rms_wfe_nm}});
  }
  const double k = static_cast<double>(sim.screens.size());
  const json j = {{"n", n},
                  {"planes", setup.planes.size()},
                  {"pupil_amplitude", gs.pupil_amplitude},
                  {"relax", gs.amplitude_relax},
                  {"escape_ratio", gs.escape_ratio},
                  {"start", gs.start == GsStart::flat ? "flat" : "tilt"},
                  {"variant_units", variant_units},
                  {"screens", sim.screens.size()},
                  {"bit_exact", all_exact},
                  {"first_difference", first_difference},
                  {"cycles_per_iteration", iteration_cycles},
                  {"bound_cycles_per_iteration", bound},
                  {"ratio_to_bound", bound > 0 ? double(iteration_cycles) / bound : 0.0},
                  {"cycles_per_frame", sum_frame / k},
                  {"iterations", sum_it / k},
                  {"assumed_clock_hz", kAssumedClockHz},
                  {"frame_time_ms_at_250mhz", sum_frame / k / kAssumedClockHz * 1e3},
                  {"lanes", o.lanes},
                  {"overlap", o.overlap},
                  {"frame_latency_us", sum_latency / k / kAssumedClockHz * 1e6},
                  {"rms_wfe_nm", sum_rtl / k},
                  {"fixed_rms_wfe_nm", sum_fix / k},
                  {"per_screen", per_screen}};
  if (o.out.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("cosim: N = %d, %zu planes, %d lane(s), passes %s, %zu screen(s) from seed %llu, RTL against the "
                "C model\n",
                n, setup.planes.size(), o.lanes, o.overlap ? "overlapped" : "back to back", sim.screens.size(),
                static_cast<unsigned long long>(sim.seeds.front()));
    std::printf("  bit-exact (every phase word, metric, status word): %s\n",
                all_exact ? "yes" : ("NO: " + first_difference).c_str());
    std::printf("  cycles per loop %llu, bound 2(P+1)N^2/L = %.0f, ratio %.4f\n",
                static_cast<unsigned long long>(iteration_cycles), bound, bound > 0 ? iteration_cycles / bound : 0.0);
    std::printf("  loops %.2f (mean), cycles per frame %.0f: %.3f ms at an assumed %.0f MHz clock\n", sum_it / k,
                sum_frame / k, sum_frame / k / kAssumedClockHz * 1e3, kAssumedClockHz / 1e6);
    std::printf("  frame latency (last input word to last phase word) %.3f us at %.0f MHz\n",
                sum_latency / k / kAssumedClockHz * 1e6, kAssumedClockHz / 1e6);
    std::printf("  residual WFE: RTL %.3f nm, C model %.3f nm (mean over screens)\n", sum_rtl / k, sum_fix / k);
    if (!o.trace.empty()) std::printf("  waveform of the first screen: %s\n", o.trace.c_str());
  }
  if (!all_exact) throw std::runtime_error("cosim: the RTL differs from the C model: " + first_difference);
}

#else

void run_cosim(const CosimOptions&) {
  throw std::invalid_argument(
      "cosim: this nlcwfs was built without Verilator, so it holds no RTL model; install Verilator "
      "(scripts/install-deps.sh) and rebuild");
}

#endif

}  // namespace

void register_cosim(CLI::App& app) {
  auto o = std::make_shared<CosimOptions>();
  CLI::App* c = app.add_subcommand("cosim", "The RTL (Verilated) against the C model on simulated screens");
  add_sensor_flags(c, o->sensor);
  c->add_flag("--json", o->out.json, "Print the results as JSON");
  add_text(c, "--trace", o->trace, "Write an FST waveform of the first screen's RTL run to this file");
  add_real(c, "--stall-in", o->stall_in, "Probability that TVALID of the detector stream is low in a cycle",
           Bounds::at_least(0.0, 0.95));
  add_real(c, "--stall-out", o->stall_out, "Probability that TREADY of the phase stream is low in a cycle",
           Bounds::at_least(0.0, 0.95));
  add_integer(c, "--lanes", o->lanes, "Lanes of the RTL top (and of the C model's clocks): 1, 2, 4, 8 or 16", 1, 16,
              [](long long v) { return v == 1 || v == 2 || v == 4 || v == 8 || v == 16; }, "1, 2, 4, 8 or 16");
  c->add_flag("--overlap", o->overlap,
              "Run the RTL top with the passes overlapped (N = 32: 1 or 4 lanes), against the C model likewise");
  c->callback([o] { run_cosim(*o); });
}

}  // namespace nlcwfs::app
