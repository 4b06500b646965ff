// nlcwfs study: the paper's design studies, each over the same seeded screens
// so that configurations are compared on equal turbulence.
//   planes     3, 4 and 5 plane sets built from the design distances
//   placement  Monte Carlo of random four-plane sets against the symmetric one
//   sampling   detector pixels per r0 (the grid follows the design calculator)
//   zmap       the symmetric four planes over a Z_near x Z_far grid (heat maps)
//   fiveplane  the symmetric four plus a fifth plane swept over --extra
//   export     the files of a finished study, from its store alone
// Every (configuration, screen) point runs on --threads workers (on every
// rank, under mpirun in an NLCWFS_MPI build) and is committed to the study's
// store as it is done; --resume skips the stored ones (docs/architecture.md,
// "The study runner"). Writes study.json,
// study.csv, study_points.csv and study.png into --out and prints a table.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <utility>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/study_report.hpp"
#include "apps/nlcwfs/study_steps.hpp"
#include "apps/nlcwfs/study_store.hpp"
#include "apps/nlcwfs/threads_flag.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#ifdef NLCWFS_HAVE_MPI
#include "apps/nlcwfs/study_mpi.hpp"
#include "model/fft.hpp"
#endif

namespace nlcwfs::app {
namespace {

struct StudyOptions {
  std::string kind;
  SensorOptions sensor;
  OutputOptions out;
  int trials = 200;
  std::string sampling = "2,3,4,5,6,8";
  std::string znear, zfar;  // zmap axes "A:B:K"; empty: the default (distance_range.hpp)
  std::string extra;        // fiveplane: the extra plane's z "A:B:K"; empty: kFiveplaneExtra
  int threads = 1;
  std::string store;  // empty: default_store_path(--out)
  bool resume = false;
};

std::vector<StudyConfig> study_configs(const StudyOptions& o) {
  if (o.kind == "planes") return plane_set_configs(o.sensor);
  if (o.kind == "placement") return placement_configs(o.sensor, o.trials);
  if (o.kind == "sampling") return sampling_configs(o.sensor, o.sampling);
  if (o.kind == "zmap") return zmap_configs(o.sensor, zmap_axes(o.sensor, o.znear, o.zfar));
  if (o.kind == "fiveplane") return fiveplane_configs(o.sensor, o.extra);
  throw std::invalid_argument("study '" + o.kind + "': allowed: planes, placement, sampling, zmap, fiveplane, export");
}

// What the store is checked against on --resume: every input that changes a
// result (not --threads, --out or --store), and each configuration's grid.
nlohmann::json describe(const StudyOptions& o, const std::vector<StudyConfig>& configs) {
  const SensorOptions& s = o.sensor;
  nlohmann::json inputs{{"diameter", s.diameter}, {"wavelength", s.wavelength}, {"dr0", s.d_r0},
                        {"px_per_r0", s.px_per_r0}, {"n", s.n}, {"planes", s.planes},
                        {"detector", s.detector_px}, {"oversample", s.oversample}, {"seed", s.seed},
                        {"photons", s.photons}, {"poisson", s.poisson}, {"read_noise", s.read_noise},
                        {"tol", s.tol}, {"max_iter", s.max_iter}, {"fft", s.fft},
                        {"pupil_amplitude", s.pupil_amplitude}, {"relax", s.relax}, {"start", s.start},
                        {"escape_ratio", s.escape_ratio}, {"escape_relax", s.escape_relax},
                        {"L0", s.L0}, {"l0", s.l0}};
  if (o.kind == "placement") inputs["trials"] = o.trials;
  if (o.kind == "sampling") inputs["sampling"] = o.sampling;
  if (o.kind == "fiveplane") inputs["extra"] = o.extra.empty() ? kFiveplaneExtra : o.extra;
  nlohmann::json list = nlohmann::json::array();
  for (const StudyConfig& c : configs) {
    const SensorSetup setup = c.options.setup();
    list.push_back({{"name", c.name}, {"planes_m", c.planes}, {"x", c.x}, {"n", setup.grid.n}, {"dx_m", setup.grid.dx}});
    if (c.near_index >= 0) list.back()["cell"] = {c.near_index, c.far_index};
  }
  nlohmann::json d{{"store_version", 1}, {"study", o.kind}, {"screens", s.screens}, {"d_r0", s.d_r0},
                   {"inputs", inputs},   {"configurations", list}};
  if (o.kind == "zmap") {  // the map's axes, the paper's two rules and the design's cell, for study_zmap_report.hpp
    const ZmapAxes axes = zmap_axes(s, o.znear, o.zfar);
    const Design design = s.design();
    d["zmap"] = {{"z_near_m", axes.z_near}, {"z_far_m", axes.z_far}, {"talbot_m", design.z_talbot},
                 {"far_rule_m", DesignInput{}.c_far * s.diameter * s.diameter / s.wavelength},
                 {"c_far", DesignInput{}.c_far}, {"design_m", {design.z_near, design.z_far}}};
  }
  return d;
}

void finish(const StudyOptions& o, OutputFolder& folder, const StudyStore& store) {
  const auto points = store.points();
  const nlohmann::json results = study_json(store.description(), points);
  write_study_files(folder, store.description(), points, results);
  folder.commit();
  if (o.out.json)
    std::cout << results.dump(2) << "\n";
  else
    print_study_table(results, folder.target());
}

// The study as steps (study_steps.hpp) over one shared state, for whichever
// runner the process has: threads alone, or mpirun ranks each with threads.
StudySteps study_steps(const StudyOptions& o) {
  struct State {
    std::vector<StudyConfig> configs;
    nlohmann::json description;
    std::vector<PreparedConfig> prepared;
    std::vector<PointRunner> runners;
    std::unique_ptr<OutputFolder> folder;
    std::optional<StudyStore> store;
  };
  auto st = std::make_shared<State>();
  const int screens = o.sensor.screens;
  StudySteps steps;
  steps.prepare = [st, o](int threads) {
    st->configs = study_configs(o);
    st->description = describe(o, st->configs);
    st->prepared = prepare_configs(st->configs, threads);
    st->runners.resize(std::size_t(std::max(1, threads)));
  };
  steps.open = [st, o] {
    st->folder = std::make_unique<OutputFolder>(o.out.out);
    st->store.emplace(StudyStore::for_run(o.store.empty() ? default_store_path(o.out.out) : o.store, st->description, o.resume));
    std::vector<int> todo;
    const auto done = st->store->points();
    for (std::size_t i = 0; i < done.size(); ++i)
      if (!done[i]) todo.push_back(int(i));
    return todo;
  };
  // The FFT sizes a point plans depend only on its grid and oversampling:
  // one point of each such configuration, thrown away, plans them all.
  steps.plan = [st] {
    std::set<std::pair<int, int>> planned;
    PointRunner runner;
    for (std::size_t c = 0; c < st->configs.size(); ++c) {
      const SensorOptions& so = st->configs[c].options;
      if (parse_fft_backend(so.fft) != FftBackend::fftw) continue;
      if (planned.insert({st->prepared[c].stream.setup.grid.n, so.oversample}).second)
        runner.run(st->prepared, int(c), 0);
    }
  };
  // With many configurations a worker takes one whole (its points still to
  // do), so it builds each reconstructor once; with few, single points, so
  // every worker keeps busy to the end. Either way a point's result is the same.
  steps.tasks = [st, screens](const std::vector<int>& todo, int workers) {
    std::vector<std::vector<int>> tasks;
    const bool whole_configs = st->configs.size() >= 4 * std::size_t(std::max(1, workers));
    for (int i : todo)
      if (tasks.empty() || !whole_configs || tasks.back().back() / screens != i / screens)
        tasks.push_back({i});
      else
        tasks.back().push_back(i);
    return tasks;
  };
  steps.compute = [st, screens](int worker, int i) {
    return st->runners[std::size_t(worker)].run(st->prepared, i / screens, i % screens);
  };
  steps.commit = [st, screens](int i, const PointResult& p) { st->store->put(i / screens, i % screens, p); };
  steps.finish = [st, o, screens](std::size_t computed) {
    finish(o, *st->folder, *st->store);
    if (!o.out.json)
      std::printf("points: %zu computed, %zu from the store %s\n", computed,
                  st->description["configurations"].size() * std::size_t(screens) - computed, st->store->path().c_str());
  };
  return steps;
}

void run_study(const StudyOptions& o) {
#ifdef NLCWFS_HAVE_MPI
  if (launched_rank() >= 0) return run_study_over_ranks(study_steps(o), o.threads);
#endif
  run_study_here(study_steps(o), o.threads);
}

// export takes --store, --out and --json only: a study's other flags are in its store.
void check_export_flags(const CLI::App& c) {
  static const std::set<std::string> allowed{"kind", "--store", "--out", "--json", "--config", "--help"};
  for (const CLI::Option* op : c.get_options())
    if (op->count() > 0 && allowed.count(op->get_name()) == 0)
      throw std::invalid_argument(op->get_name() +
                                  ": study export writes a stored study as it is; allowed: --store, --out, --json");
}

void run_export(const StudyOptions& o, const CLI::App& c) {
  check_export_flags(c);
  if (o.store.empty()) throw std::invalid_argument("study export needs --store FILE (the store a study wrote)");
  const StudyStore store = StudyStore::existing(o.store);
  std::size_t missing = 0;
  const auto points = store.points();
  for (const auto& p : points) missing += p ? 0 : 1;
  if (missing > 0)
    throw std::invalid_argument("--store '" + o.store + "': the study is unfinished (" + std::to_string(missing) +
                                " of " + std::to_string(points.size()) +
                                " points missing); allowed: a finished store (run the study again with --resume)");
  OutputFolder folder(o.out.out);
  finish(o, folder, store);
}

}  // namespace

void register_study(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* c = app.add_subcommand("study", "The paper's studies: plane number, placement, sampling, Z-map, five planes; export a store");
  c->add_option("kind", o->kind, "planes, placement, sampling, zmap, fiveplane, or export (the files of a stored study)")->required();
  o->sensor.screens = 16;  // before the flags, so --help shows it
  add_sensor_flags(c, o->sensor);
  add_output_flags(c, o->out, "Output folder");
  add_integer(c, "--trials", o->trials, "placement: number of random four-plane sets", 1, 100000);
  add_list(c, "--sampling", o->sampling, "sampling: px per r0 values, comma-separated", Bounds::positive());
  add_log_range(c, "--znear", o->znear, "zmap: Z_near values A:B:K, m, log-spaced (default: 6 from Z/4 to 4 Z of the design's)");
  add_log_range(c, "--zfar", o->zfar, "zmap: Z_far values A:B:K, m, log-spaced (default: 6 from Z/4 to 4 Z of the design's)");
  add_text(c, "--extra", o->extra,
           std::string("fiveplane: the extra plane's z values A:B:K, m, evenly spaced (default ") + kFiveplaneExtra +
               "; write --extra=-A:B:K)");
  add_threads_flag(c, o->threads);
  add_text(c, "--store", o->store, "Results store, SQLite (default: <out>.sqlite next to the --out folder)");
  c->add_flag("--resume", o->resume, "Keep the store's finished points and compute only the others");
  o->out.out = "study";
#ifdef NLCWFS_HAVE_MPI
  // Under mpirun only rank 0 speaks: the others' terminal output (bad input
  // included, which every rank finds alike) goes nowhere (study_mpi.hpp).
  c->preparse_callback([](std::size_t) { route_rank_output(); });
#endif
  c->callback([o, c] {
    if (o->kind == "export") {
#ifdef NLCWFS_HAVE_MPI
      if (launched_rank() > 0) return;  // export is rank 0's alone: it only reads the store
#endif
      run_export(*o, *c);
    } else {
      run_study(*o);
    }
  });
}

}  // namespace nlcwfs::app
