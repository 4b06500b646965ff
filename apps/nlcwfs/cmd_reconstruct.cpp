// nlcwfs reconstruct: GS reconstruction of a simulation folder (--in), or of
// screens simulated on the spot from the sensor flags; and nlcwfs run, the
// main job: the built-in default configuration simulated, reconstructed,
// summarised, everything written into one results folder. --engine picks the
// double reference (model/) or the fixed-point C model (hls/, engine.hpp);
// both write the same files and JSON keys.
#include <iostream>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/engine.hpp"
#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

struct ReconstructOptions {
  SensorOptions sensor;
  OutputOptions out;
  std::string in;
  std::string engine = "double";
  WidthFlags widths;
  std::string initial;
};

void run_reconstruct(const ReconstructOptions& o, bool save_simulation) {
  check_engine(o.engine);
  const bool fixed = o.engine == "fixed";
  if (!fixed && o.widths.given())
    throw std::invalid_argument(o.widths.given_name() + " sets a fixed-point width: it needs --engine fixed");
  if (fixed && !o.initial.empty())
    throw std::invalid_argument("--initial '" + o.initial +
                                "': the fixed engine always starts from a flat phase; allowed with --engine double");
  const GsConfig gs = o.sensor.gs();
  // Reject an unsupported size or widths before any simulation work.
  if (fixed && o.in.empty()) check_fixed_supported(o.sensor.setup().grid.n, o.widths.widths);
  if (o.in.empty()) check_run_memory(o.sensor.setup(), o.sensor.oversample, true);
  OutputFolder folder(o.out.out);
  const Simulation sim = o.in.empty() ? simulate_screens(o.sensor) : read_simulation(o.in);
  if (fixed) check_fixed_supported(sim.setup.grid.n, o.widths.widths);
  if (save_simulation) write_simulation(folder, sim, o.sensor.oversample);
  const Field start = o.initial.empty() ? Field() : initial_field(sim.setup, o.initial);
  const Reconstruction rec = fixed ? reconstruct_screens_fixed(sim, gs, o.widths.widths)
                                   : reconstruct_screens(sim, gs, o.initial.empty() ? nullptr : &start);
  nlohmann::json metrics = metrics_json(sim, rec);
  write_reconstruction(folder, sim, rec, metrics);
  folder.commit();
  if (o.out.json) {
    std::cout << metrics.dump(2) << "\n";
  } else {
    print_summary(sim, metrics);
    std::cout << "results in " << folder.target() << "/\n";
  }
}

void add_reconstruct_flags(CLI::App* c, ReconstructOptions& o) {
  add_sensor_flags(c, o.sensor);
  add_output_flags(c, o.out, "Output folder");
  add_text(c, "--engine", o.engine, "Reconstruction engine: double (model/) or fixed (hls/ C model)");
  add_width_flags(c, o.widths);
  add_text(c, "--initial", o.initial, "Initial pupil phase, FITS N x N in rad (default: flat)");
}

}  // namespace

void register_reconstruct(CLI::App& app) {
  auto o = std::make_shared<ReconstructOptions>();
  CLI::App* c = app.add_subcommand("reconstruct", "Reconstruct the pupil phase with the multi-plane GS loop");
  add_reconstruct_flags(c, *o);
  add_text(c, "--in", o->in, "Folder written by nlcwfs simulate (default: simulate from the sensor flags)");
  o->out.out = "reconstruction";
  c->callback([o] { run_reconstruct(*o, false); });
}

void register_run(CLI::App& app) {
  auto o = std::make_shared<ReconstructOptions>();
  CLI::App* c = app.add_subcommand("run", "The main job: simulate and reconstruct the default configuration");
  add_reconstruct_flags(c, *o);
  o->out.out = "results";
  c->callback([o] { run_reconstruct(*o, true); });
}

}  // namespace nlcwfs::app
