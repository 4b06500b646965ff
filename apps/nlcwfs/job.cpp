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
#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/screen_stream.hpp"
#include "apps/nlcwfs/unwrap_check.hpp"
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
  const ScreenStream st = simulated_stream(o);
  check_run_memory(st.setup, o.oversample, false);
  // Held whole (study, compare, cosim): their screens are few.
  check_memory(double(st.count) * (8.0 * double(st.setup.planes.size()) + 8.0) * st.setup.grid.n *
                   double(st.setup.grid.n),
               flag_label("--screens") + " = " + std::to_string(st.count) + " screens held together");
  Simulation sim;
  sim.setup = st.setup;
  Progress progress("simulating screen", st.count);
  for (int s = 0; s < st.count; ++s) {
    std::uint64_t seed = 0;
    sim.screens.push_back(st.screen(s, &seed));
    sim.seeds.push_back(seed);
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
  SimulationWriter w(out, sim.setup, int(sim.screens.size()), oversample);
  for (std::size_t s = 0; s < sim.screens.size(); ++s) w.add(int(s), sim.screens[s], sim.seeds[s]);
  w.commit();
}

Simulation read_simulation(const std::string& folder) {
  const ScreenStream st = folder_stream(folder);
  check_memory(double(st.count) * 8.0 * double(st.setup.planes.size() + 1) * st.setup.grid.n *
                       double(st.setup.grid.n) +
                   reconstruction_bytes(st.setup),
               "reading --in '" + folder + "' (" + std::to_string(st.count) + " screens held together)");
  Simulation sim;
  sim.setup = st.setup;
  sim.has_truth = st.has_truth;
  for (int s = 0; s < st.count; ++s) {
    std::uint64_t seed = 0;
    sim.screens.push_back(st.screen(s, &seed));
    sim.seeds.push_back(seed);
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

Reconstruction reconstruct_screens(const Simulation& sim, const GsConfig& gs, const Field* initial,
                                   const std::string& progress_label) {
  GsReconstructor rec(sim.setup, gs);
  Reconstruction out;
  Progress progress(progress_label, progress_label.empty() ? 0 : int(sim.screens.size()));
  for (const Measurement& m : sim.screens) {
    out.results.push_back(rec.run(m.intensities, initial, sim.has_truth ? &m.true_phase : nullptr));
    if (sim.has_truth) out.scores.push_back(score_reconstruction(sim.setup, out.results.back(), m));
    if (!progress_label.empty()) progress.step();
  }
  return out;
}

nlohmann::json metrics_json(const Simulation& sim, const Reconstruction& rec) {
  nlohmann::json j, per = nlohmann::json::array();
  double wfe = 0, wrapped = 0, strehl = 0, iters = 0, time = 0;
  long negative = 0;
  int converged = 0, unwrap_failures = 0;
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
      unwrap_failures += unwrap_failed(sc) ? 1 : 0;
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
  j["not_converged"] = int(rec.results.size()) - converged;
  if (sim.has_truth) j["unwrap_failures"] = unwrap_failures;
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
  ReconstructionWriter w(out, sim.setup, int(rec.results.size()), sim.has_truth);
  for (std::size_t s = 0; s < rec.results.size(); ++s) w.add(rec.results[s], sim.has_truth ? &rec.scores[s] : nullptr);
  w.commit();
  write_results(out, sim, rec, metrics);
}

void write_results(const OutputFolder& out, const Simulation& sim, const Reconstruction& rec,
                   const nlohmann::json& metrics) {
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
              s.grid.n, s.grid.dx, s.diameter, s.grid.wavelength, s.planes.size(), m["screens"].get<std::size_t>());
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
  std::printf("  %-26s %9d/%zu\n", "converged", m["converged"].get<int>(), m["screens"].get<std::size_t>());
  std::printf("  %-26s %12.3f\n", "GS time (s, all screens)", m["time_s"].get<double>());
  if (fixed) {
    std::printf("  %-26s %12ld\n", "saturations (kernel)", m["saturations"].get<long>());
    std::printf("  %-26s %12ld\n", "detector words clamped", m["detector_saturations"].get<long>());
    std::printf("  %-26s %12.0f\n", "cycles per frame (mean)", m["cycles"].get<double>());
  }
}

}  // namespace nlcwfs::app
