#include "apps/nlcwfs/job.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/io/atomic_file.hpp"
#include "apps/nlcwfs/pictures.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/screen_header.hpp"
#include "model/phase_screen.hpp"
#include "model/propagator.hpp"
#include "model/pupil.hpp"

namespace fs = std::filesystem;

namespace nlcwfs::app {

std::string screen_file(const std::string& stem, int s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_s%03d.fits", s);
  return stem + buf;
}

Simulation simulate_screens(const SensorOptions& o) {
  Simulation sim;
  sim.setup = o.setup();
  check_run_memory(sim.setup, o.oversample, false);
  const FftBackend fft = parse_fft_backend(o.fft);
  const ScreenParams sp = o.screen_params();
  // Warnings depend on |z| only: say each once.
  std::vector<std::string> said = o.planes.empty() ? o.design().warnings : std::vector<std::string>{};
  for (const auto& w : said) std::cerr << "nlcwfs: warning: " << w << "\n";
  for (double z : sim.setup.planes)
    for (const auto& w : propagation_warnings(sim.setup.grid, z, sim.setup.diameter, sp.r0))
      if (std::find(said.begin(), said.end(), w) == said.end()) {
        std::cerr << "nlcwfs: warning: " << w << "\n";
        said.push_back(w);
      }
  Progress progress("simulating screen", o.screens);
  for (int s = 0; s < o.screens; ++s) {
    const Image phase = make_phase_screen(sp, o.screen_seed(s));
    sim.screens.push_back(simulate_measurement(sim.setup, o.oversample, phase, fft, o.noise(s)));
    sim.seeds.push_back(o.screen_seed(s));
    progress.step();
  }
  return sim;
}

std::vector<io::Card> setup_cards(const SensorSetup& s) {
  std::vector<io::Card> c{{"DX", s.grid.dx, "detector pitch, m"},
                          {"WAVELEN", s.grid.wavelength, "wavelength, m"},
                          {"DIAM", s.diameter, "pupil diameter, m"},
                          {"DETPX", long(s.detector_px), "detector crop side, px (0: whole grid)"},
                          {"PHOTONS", s.photons, "photons in the pupil, all planes"},
                          {"NPLANES", long(s.planes.size()), "measurement planes"}};
  for (std::size_t k = 0; k < s.planes.size(); ++k)
    c.push_back({"Z" + std::to_string(k + 1), s.planes[k], "plane distance, m, loop order"});
  return c;
}

void write_simulation(const OutputFolder& out, const Simulation& sim, int oversample) {
  std::vector<Image> truth;
  for (std::size_t s = 0; s < sim.screens.size(); ++s) {
    auto cards = setup_cards(sim.setup);
    cards.push_back({"BUNIT", std::string("photons"), "per detector pixel"});
    cards.push_back({"OVERSAMP", long(oversample), "truth oversampling K"});
    cards.push_back({"SEED", long(sim.seeds[s]), "phase screen seed"});
    io::write_cube(out.file(screen_file("intensities", int(s))), sim.screens[s].intensities, cards);
    truth.push_back(sim.screens[s].true_phase);
  }
  auto cards = setup_cards(sim.setup);
  cards.push_back({"BUNIT", std::string("rad"), "pupil phase at the detector pitch"});
  io::write_cube(out.file("true_phase.fits"), truth, cards);
}

Simulation read_simulation(const std::string& folder) {
  if (!fs::is_directory(folder))
    throw std::invalid_argument("--in '" + folder + "': not a folder (give the --out folder of nlcwfs simulate)");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("intensities_s", 0) == 0 && e.path().extension() == ".fits") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::invalid_argument("--in '" + folder + "': holds no intensities_sNNN.fits");

  Simulation sim;
  // Every screen's header is checked on its own and against the first's.
  const ScreenHeader first = read_screen_header(files[0]);
  // Before any pixel is read: the folder's screens are all held (read_cube).
  check_memory(double(files.size()) * 8.0 * double(first.setup.planes.size()) * first.setup.grid.n *
                       double(first.setup.grid.n) +
                   reconstruction_bytes(first.setup),
               "reconstructing --in '" + folder + "' (" + std::to_string(files.size()) + " screens)");
  sim.setup = first.setup;
  const SensorSetup& s = sim.setup;
  for (const auto& w : first.warnings) std::cerr << "nlcwfs: warning: '" << files[0] << "': " << w << "\n";
  for (const std::string& f : files) {
    const ScreenHeader h = f == files[0] ? first : read_screen_header(f);
    require_same_setup(first, files[0], h, f);
    Measurement m;
    m.intensities = io::read_cube(f, io::Shape::square, long(s.planes.size()));
    double light = 0;
    for (const Image& plane : m.intensities) light += plane.sum();
    if (!(light > 0))  // else the loop ends in a division by a zero energy, far from the file
      throw std::invalid_argument("'" + f + "': every intensity is zero; allowed: planes that hold light");
    sim.screens.push_back(std::move(m));
    sim.seeds.push_back(h.seed);
  }

  const std::string truth = folder + "/true_phase.fits";
  sim.has_truth = fs::exists(truth);
  if (sim.has_truth) {
    const auto phases = io::read_cube(truth, io::Shape::square, long(files.size()));
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (phases[i].rows() != s.grid.n)
        throw std::invalid_argument("'" + truth + "': planes are " + std::to_string(phases[i].rows()) +
                                    " px, the intensities' are " + std::to_string(s.grid.n));
      Measurement& m = sim.screens[i];
      m.true_phase = phases[i];
      m.true_field = pupil_field(s, m.true_phase);
    }
  }
  return sim;
}

Field initial_field(const SensorSetup& setup, const std::string& phase_fits) {
  const Image phase = io::read_image(phase_fits, io::Shape::square);
  const int n = setup.grid.n;
  if (phase.rows() != n)
    throw std::invalid_argument("--initial '" + phase_fits + "': phase is " + std::to_string(phase.rows()) + " x " +
                                std::to_string(phase.cols()) + ", the grid is " + std::to_string(n) + " x " +
                                std::to_string(n));
  return pupil_field(setup, phase);
}

Reconstruction reconstruct_screens(const Simulation& sim, const GsConfig& gs, const Field* initial) {
  GsReconstructor rec(sim.setup, gs);
  Reconstruction out;
  Progress progress("reconstructing screen", int(sim.screens.size()));
  for (const Measurement& m : sim.screens) {
    out.results.push_back(rec.run(m.intensities, initial, sim.has_truth ? &m.true_phase : nullptr));
    if (sim.has_truth) out.scores.push_back(score_reconstruction(sim.setup, out.results.back(), m));
    progress.step();
  }
  return out;
}

nlohmann::json metrics_json(const Simulation& sim, const Reconstruction& rec) {
  nlohmann::json j, per = nlohmann::json::array();
  double wfe = 0, wrapped = 0, strehl = 0, iters = 0, time = 0;
  long negative = 0;
  int converged = 0;
  const double n = double(rec.results.size());
  for (std::size_t s = 0; s < rec.results.size(); ++s) {
    const GsResult& r = rec.results[s];
    nlohmann::json e{{"seed", sim.seeds[s]},
                     {"iterations", r.iterations},
                     {"converged", r.converged},
                     {"time_s", r.seconds},
                     {"negative_pixels", r.negative_pixels}};
    nlohmann::json change = nlohmann::json::array(), residual = nlohmann::json::array();
    for (const GsStep& h : r.history) {
      change.push_back(h.change_m * 1e9);
      if (sim.has_truth) residual.push_back(h.residual_m * 1e9);
    }
    e["change_nm"] = change;
    if (!rec.fixed.empty()) {
      const FixedStatus& f = rec.fixed[s];
      e["saturations"] = f.saturations;
      e["detector_saturations"] = f.detector_saturations;
      e["cycles"] = f.cycles;
      e["cycles_model"] = f.cycles_model;
      e["gain_words_per_photon"] = f.gain;
    }
    if (sim.has_truth) {
      const Score& sc = rec.scores[s];
      e["rms_wfe_nm"] = sc.rms_wfe_nm;
      e["rms_wfe_wrapped_nm"] = sc.rms_wfe_wrapped_nm;
      e["strehl"] = sc.strehl;
      e["residual_nm"] = residual;
      wfe += sc.rms_wfe_nm / n;
      wrapped += sc.rms_wfe_wrapped_nm / n;
      strehl += sc.strehl / n;
    }
    iters += r.iterations / n;
    time += r.seconds;
    negative += r.negative_pixels;
    converged += r.converged ? 1 : 0;
    per.push_back(e);
  }
  j["engine"] = rec.engine;
  j["screens"] = rec.results.size();
  if (sim.has_truth) {
    j["rms_wfe_nm"] = wfe;
    j["rms_wfe_wrapped_nm"] = wrapped;
    j["strehl"] = strehl;
  }
  j["iterations"] = iters;
  j["converged"] = converged;
  j["time_s"] = time;
  j["negative_pixels"] = negative;
  if (!rec.fixed.empty()) {
    long sat = 0, det = 0;
    double cycles = 0, cycles_model = 0;
    for (const FixedStatus& f : rec.fixed) {
      sat += f.saturations;
      det += f.detector_saturations;
      cycles += double(f.cycles) / n;
      cycles_model += double(f.cycles_model) / n;
    }
    j["saturations"] = sat;
    j["detector_saturations"] = det;
    j["cycles"] = cycles;
    j["cycles_model"] = cycles_model;
    j["widths"] = {{"data_bits", rec.data_bits}, {"coef_bits", rec.coef_bits}, {"cordic_iters", rec.cordic_iters}};
  }
  j["n"] = sim.setup.grid.n;
  j["dx_m"] = sim.setup.grid.dx;
  j["planes_m"] = sim.setup.planes;
  j["per_screen"] = per;
  return j;
}

void write_reconstruction(const OutputFolder& out, const Simulation& sim, const Reconstruction& rec,
                          const nlohmann::json& metrics) {
  std::vector<Image> phases, unwrapped, residual;
  for (std::size_t s = 0; s < rec.results.size(); ++s) {
    phases.push_back(rec.results[s].phase);
    if (sim.has_truth) {
      unwrapped.push_back(rec.scores[s].unwrapped_phase);
      residual.push_back(rec.scores[s].residual_phase);
    }
  }
  auto cards = setup_cards(sim.setup);
  cards.push_back({"BUNIT", std::string("rad"), "wrapped pupil phase, (S, N, N)"});
  io::write_cube(out.file("reconstructed_phase.fits"), phases, cards);
  if (sim.has_truth) {
    cards.back() = {"BUNIT", std::string("rad"), "unwrapped pupil phase, zero mean"};
    io::write_cube(out.file("unwrapped_phase.fits"), unwrapped, cards);
    cards.back() = {"BUNIT", std::string("rad"), "unwrapped - true, inner 95% pupil"};
    io::write_cube(out.file("residual_phase.fits"), residual, cards);
  }
  {
    io::AtomicFile f(out.file("metrics.json"));
    std::ofstream os(f.temp_path());
    os << metrics.dump(2) << "\n";
    os.close();
    if (!os) throw std::runtime_error("cannot write '" + out.file("metrics.json") + "'");
    f.commit();
  }
  write_pictures(out, sim, rec);
}

void print_summary(const Simulation& sim, const nlohmann::json& m) {
  const auto& s = sim.setup;
  std::printf("nlCWFS reconstruction: N = %d, dx = %.4g m, D = %g m, lambda = %g m, %zu planes, %zu screen(s)\n",
              s.grid.n, s.grid.dx, s.diameter, s.grid.wavelength, s.planes.size(), sim.screens.size());
  const bool fixed = m["engine"] == "fixed";
  if (fixed)
    std::printf("  engine: fixed point (hls/ C model), data %d bits, coefficients %d bits, CORDIC %d iterations\n",
                m["widths"]["data_bits"].get<int>(), m["widths"]["coef_bits"].get<int>(),
                m["widths"]["cordic_iters"].get<int>());
  std::printf("  %-26s %12s\n", "metric", "value");
  if (sim.has_truth) {
    std::printf("  %-26s %12.3f\n", "residual WFE (nm RMS)", m["rms_wfe_nm"].get<double>());
    std::printf("  %-26s %12.3f\n", "  wrapped (nm RMS)", m["rms_wfe_wrapped_nm"].get<double>());
    std::printf("  %-26s %12.4f\n", "Strehl (field)", m["strehl"].get<double>());
  }
  std::printf("  %-26s %12.2f\n", "iterations (mean)", m["iterations"].get<double>());
  std::printf("  %-26s %9d/%zu\n", "converged", m["converged"].get<int>(), sim.screens.size());
  std::printf("  %-26s %12.3f\n", "GS time (s, all screens)", m["time_s"].get<double>());
  if (fixed) {
    std::printf("  %-26s %12ld\n", "saturations (kernel)", m["saturations"].get<long>());
    std::printf("  %-26s %12ld\n", "detector words clamped", m["detector_saturations"].get<long>());
    std::printf("  %-26s %12.0f\n", "cycles per frame (mean)", m["cycles"].get<double>());
  }
}

}  // namespace nlcwfs::app
