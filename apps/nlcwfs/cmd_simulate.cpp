// nlcwfs simulate: measurement-plane intensities and the true phase of
// seeded screens, written into the --out folder.
#include <algorithm>
#include <iostream>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/screen_stream.hpp"
#include "apps/nlcwfs/threads_flag.hpp"
#include "apps/nlcwfs/worker_memory.hpp"
#include "apps/nlcwfs/worker_pool.hpp"

namespace nlcwfs::app {
namespace {

struct SimulateOptions {
  SensorOptions sensor;
  OutputOptions out;
  int threads = 1;
};

void run_simulate(const SimulateOptions& o) {
  const ScreenStream st = simulated_stream(o.sensor);
  check_workers_memory(st.setup, o.sensor.oversample, false, o.threads);
  OutputFolder folder(o.out.out);
  // Batches of --threads screens simulated at once, each written as soon as
  // its batch is done, in screen order (screen_stream.hpp): the same files
  // for every --threads.
  SimulationWriter writer(folder, st.setup, st.count, o.sensor.oversample);
  Progress progress("simulating screen", st.count);
  for (int first = 0; first < st.count; first += o.threads) {
    const int count = std::min(o.threads, st.count - first);
    std::vector<Measurement> ms(static_cast<std::size_t>(count));
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(count));
    run_parallel(count, o.threads, [&](int, int i) {
      ms[std::size_t(i)] = st.screen(first + i, &seeds[std::size_t(i)]);
      progress.step();
    });
    for (int i = 0; i < count; ++i) writer.add(first + i, ms[std::size_t(i)], seeds[std::size_t(i)]);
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
  add_threads_flag(c, o->threads);
  o->out.out = "simulation";
  c->callback([o] { run_simulate(*o); });
}

}  // namespace nlcwfs::app
