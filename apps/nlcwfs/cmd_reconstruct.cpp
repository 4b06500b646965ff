// nlcwfs reconstruct: GS reconstruction of a simulation folder (--in), or of
// screens simulated on the spot from the sensor flags; and nlcwfs run, the
// main job: the built-in default configuration simulated, reconstructed,
// summarised, everything written into one results folder. --engine picks the
// double reference (model/) or the fixed-point C model (hls/, engine.hpp);
// both write the same files and JSON keys.
#include <algorithm>
#include <iostream>
#include <memory>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/engine.hpp"
#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/screen_stream.hpp"
#include "apps/nlcwfs/threads_flag.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "apps/nlcwfs/worker_memory.hpp"
#include "apps/nlcwfs/worker_pool.hpp"

namespace nlcwfs::app {
namespace {

struct ReconstructOptions {
  SensorOptions sensor;
  OutputOptions out;
  std::string in;
  std::string engine = "double";
  WidthFlags widths;
  std::string initial;
  int threads = 1;
};

void run_reconstruct(const ReconstructOptions& o, bool save_simulation) {
  check_engine_options(o.engine, o.widths, o.initial.empty() ? "" : "--initial '" + o.initial + "'");
  const bool fixed = o.engine == "fixed";
  const GsConfig gs = o.sensor.gs();
  // Reject an unsupported size or widths before any simulation work.
  if (fixed && o.in.empty()) check_fixed_supported(o.sensor.setup().grid.n, o.widths.widths, gs);
  const ScreenStream st = o.in.empty() ? simulated_stream(o.sensor) : folder_stream(o.in);
  if (fixed) check_fixed_supported(st.setup.grid.n, o.widths.widths, gs);
  check_workers_memory(st.setup, o.in.empty() ? o.sensor.oversample : 0, true, o.threads);
  const Field start = o.initial.empty() ? Field() : initial_field(st.setup, o.initial);
  OutputFolder folder(o.out.out);

  // Screen by screen: simulated or read, written, reconstructed, written
  // (screen_stream.hpp); only screen 0's images are kept, for the pictures.
  std::unique_ptr<SimulationWriter> sim_writer;
  if (save_simulation) sim_writer = std::make_unique<SimulationWriter>(folder, st.setup, st.count, o.sensor.oversample);
  ReconstructionWriter rec_writer(folder, st.setup, st.count, st.has_truth);
  Simulation sim;
  sim.setup = st.setup;
  sim.has_truth = st.has_truth;
  Reconstruction rec;
  // Batches of --threads screens: simulated (or read, in order) and
  // reconstructed at once, one reconstructor per worker, then written in
  // screen order, so the files are the same for every --threads.
  const int threads = o.threads;
  std::vector<std::unique_ptr<GsReconstructor>> gs_double(static_cast<std::size_t>(threads));
  Progress progress("screen", st.count);
  for (int first = 0; first < st.count; first += threads) {
    const int count = std::min(threads, st.count - first);
    std::vector<Measurement> ms(static_cast<std::size_t>(count));
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(count));
    std::vector<Reconstruction> got(static_cast<std::size_t>(count));
    if (!st.any_order)
      for (int i = 0; i < count; ++i) ms[std::size_t(i)] = st.screen(first + i, &seeds[std::size_t(i)]);
    run_parallel(count, threads, [&](int w, int i) {
      Measurement& m = ms[std::size_t(i)];
      if (st.any_order) m = st.screen(first + i, &seeds[std::size_t(i)]);
      Reconstruction& r = got[std::size_t(i)];
      if (fixed) {
        Simulation one;
        one.setup = st.setup;
        one.has_truth = st.has_truth;
        one.screens.push_back(m);
        r = reconstruct_screens_fixed(one, gs, o.widths.widths, "");
      } else {
        std::unique_ptr<GsReconstructor>& g = gs_double[std::size_t(w)];
        if (!g) g = std::make_unique<GsReconstructor>(st.setup, gs);
        r.results.push_back(g->run(m.intensities, o.initial.empty() ? nullptr : &start,
                                   st.has_truth ? &m.true_phase : nullptr));
        if (st.has_truth) r.scores.push_back(score_reconstruction(st.setup, r.results.back(), m));
      }
      progress.step();
    });
    for (int i = 0; i < count; ++i) {
      const int s = first + i;
      Measurement& m = ms[std::size_t(i)];
      Reconstruction& r = got[std::size_t(i)];
      if (sim_writer) sim_writer->add(s, m, seeds[std::size_t(i)]);
      if (fixed) {
        rec.engine = r.engine;
        rec.data_bits = r.data_bits;
        rec.coef_bits = r.coef_bits;
        rec.cordic_iters = r.cordic_iters;
        rec.fixed.push_back(r.fixed[0]);
      }
      rec.results.push_back(std::move(r.results[0]));
      if (st.has_truth) rec.scores.push_back(std::move(r.scores[0]));
      rec_writer.add(rec.results.back(), st.has_truth ? &rec.scores.back() : nullptr);
      sim.seeds.push_back(seeds[std::size_t(i)]);
      if (s == 0) {
        sim.screens.push_back(std::move(m));
      } else {  // written: keep the numbers only
        rec.results.back().field = Field();
        rec.results.back().phase = Image();
        if (st.has_truth) rec.scores.back().unwrapped_phase = rec.scores.back().residual_phase = Image();
      }
    }
  }
  if (sim_writer) sim_writer->commit();
  rec_writer.commit();
  nlohmann::json metrics = metrics_json(sim, rec);
  write_results(folder, sim, rec, metrics);
  folder.commit();
  if (o.out.json) {
    std::cout << metrics.dump(2) << "\n";
  } else {
    print_summary(sim, metrics);
    std::cout << "results in " << folder.target() << "/\n";
  }
}

// With --in the setup and the screens come from the folder's headers, so a
// flag that would set them is refused by name rather than ignored.
void check_no_setup_flags(const CLI::App& c) {
  static const char* const kSetupFlags[] = {"--diameter", "--wavelength", "--dr0",     "--px-per-r0",
                                            "--n",        "--planes",     "--detector", "--oversample",
                                            "--screens",  "--seed",       "--photons",  "--poisson",
                                            "--read-noise", "--L0",       "--l0"};
  for (const char* f : kSetupFlags)
    if (c.count(f) > 0)
      throw std::invalid_argument(flag_label(f) +
                                  ": with --in the setup and the screens come from the folder's headers; "
                                  "allowed with --in: --tol, --max-iter, --fft, --engine, the width flags, "
                                  "--initial, --threads, --out, --json, --max-memory");
}

void add_reconstruct_flags(CLI::App* c, ReconstructOptions& o) {
  add_sensor_flags(c, o.sensor);
  add_output_flags(c, o.out, "Output folder");
  add_text(c, "--engine", o.engine, "Reconstruction engine: double (model/) or fixed (hls/ C model)");
  add_width_flags(c, o.widths);
  add_text(c, "--initial", o.initial, "Initial pupil phase, FITS N x N in rad (default: flat)");
  add_threads_flag(c, o.threads);
}

}  // namespace

void register_reconstruct(CLI::App& app) {
  auto o = std::make_shared<ReconstructOptions>();
  CLI::App* c = app.add_subcommand("reconstruct", "Reconstruct the pupil phase with the multi-plane GS loop");
  add_reconstruct_flags(c, *o);
  add_text(c, "--in", o->in, "Folder written by nlcwfs simulate (default: simulate from the sensor flags)");
  o->out.out = "reconstruction";
  c->callback([o, c] {
    if (!o->in.empty()) check_no_setup_flags(*c);
    run_reconstruct(*o, false);
  });
}

void register_run(CLI::App& app) {
  auto o = std::make_shared<ReconstructOptions>();
  CLI::App* c = app.add_subcommand("run", "The main job: simulate and reconstruct the default configuration");
  add_reconstruct_flags(c, *o);
  o->out.out = "results";
  c->callback([o] { run_reconstruct(*o, true); });
}

}  // namespace nlcwfs::app
