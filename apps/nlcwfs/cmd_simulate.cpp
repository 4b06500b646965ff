// nlcwfs simulate: measurement-plane intensities and the true phase of
// seeded screens, written into the --out folder.
#include <iostream>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/screen_stream.hpp"

namespace nlcwfs::app {
namespace {

struct SimulateOptions {
  SensorOptions sensor;
  OutputOptions out;
};

void run_simulate(const SimulateOptions& o) {
  const ScreenStream st = simulated_stream(o.sensor);
  check_run_memory(st.setup, o.sensor.oversample, false);
  OutputFolder folder(o.out.out);
  // Each screen is written as soon as it is simulated (screen_stream.hpp).
  SimulationWriter writer(folder, st.setup, st.count, o.sensor.oversample);
  Progress progress("simulating screen", st.count);
  for (int s = 0; s < st.count; ++s) {
    std::uint64_t seed = 0;
    const Measurement m = st.screen(s, &seed);
    writer.add(s, m, seed);
    progress.step();
  }
  writer.commit();
  folder.commit();
  Simulation sim;  // what the summary needs
  sim.setup = st.setup;
  if (o.out.json) {
    nlohmann::json j{{"out", folder.target()},
                     {"screens", st.count},
                     {"n", sim.setup.grid.n},
                     {"dx_m", sim.setup.grid.dx},
                     {"planes_m", sim.setup.planes}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << st.count << " screen(s) of " << sim.setup.planes.size() << " planes, "
              << sim.setup.grid.n << " x " << sim.setup.grid.n << " px, into " << folder.target() << "\n";
  }
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* c = app.add_subcommand("simulate", "Simulate measurement-plane intensities and the true phase");
  add_sensor_flags(c, o->sensor);
  add_output_flags(c, o->out, "Output folder");
  o->out.out = "simulation";
  c->callback([o] { run_simulate(*o); });
}

}  // namespace nlcwfs::app
