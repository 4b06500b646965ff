// Screen streams and the writers that follow them (screen_stream.hpp).
#include "apps/nlcwfs/screen_stream.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/screen_header.hpp"
#include "model/phase_screen.hpp"
#include "model/propagator.hpp"
#include "model/pupil.hpp"

namespace fs = std::filesystem;

namespace nlcwfs::app {

Measurement measure_screen(const SensorOptions& o, const SensorSetup& setup, const Image& fine_phase, int s) {
  return simulate_measurement(setup, o.oversample, fine_phase, parse_fft_backend(o.fft), o.noise(s));
}

std::vector<std::string> sensor_warnings(const SensorOptions& o, const SensorSetup& setup) {
  std::vector<std::string> said = o.planes.empty() ? o.design().warnings : std::vector<std::string>{};
  for (double z : setup.planes)
    for (const auto& w : propagation_warnings(setup.grid, z, setup.diameter, o.diameter / o.d_r0))
      if (std::find(said.begin(), said.end(), w) == said.end()) said.push_back(w);
  return said;
}

void check_light(const std::vector<Image>& intensities, const std::string& source) {
  double light = 0;
  for (const Image& plane : intensities) light += plane.sum();
  // NaN passes: the loop refuses it by plane (model/gs.cpp), the FITS reader before.
  if (light <= 0.0) throw std::invalid_argument(source + ": every intensity is zero; allowed: planes that hold light");
}

ScreenStream simulated_stream(const SensorOptions& o) {
  ScreenStream st;
  st.setup = o.setup();
  st.count = o.screens;
  parse_fft_backend(o.fft);  // a bad --fft is refused before any screen
  const ScreenParams sp = o.screen_params();
  for (const auto& w : sensor_warnings(o, st.setup)) std::cerr << "nlcwfs: warning: " << w << "\n";
  const SensorSetup setup = st.setup;
  st.screen = [o, setup, sp](int s, std::uint64_t* seed) {
    *seed = o.screen_seed(s);
    return measure_screen(o, setup, make_phase_screen(sp, *seed), s);
  };
  st.any_order = true;
  return st;
}

ScreenStream folder_stream(const std::string& folder) {
  if (!fs::is_directory(folder))
    throw std::invalid_argument("--in '" + folder + "': not a folder (give the --out folder of nlcwfs simulate)");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("intensities_s", 0) == 0 && e.path().extension() == ".fits") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::invalid_argument("--in '" + folder + "': holds no intensities_sNNN.fits");

  // Every header before any pixel: a bad screen late in the folder stops the run before it starts.
  const ScreenHeader first = read_screen_header(files[0]);
  for (const auto& w : first.warnings) std::cerr << "nlcwfs: warning: '" << files[0] << "': " << w << "\n";
  std::vector<std::uint64_t> seeds{first.seed};
  for (std::size_t i = 1; i < files.size(); ++i) {
    const ScreenHeader h = read_screen_header(files[i]);
    require_same_setup(first, files[0], h, files[i]);
    seeds.push_back(h.seed);
  }
  ScreenStream st;
  st.setup = first.setup;
  st.count = int(files.size());
  const std::string truth = folder + "/true_phase.fits";
  st.has_truth = fs::exists(truth);
  std::shared_ptr<io::CubeReader> truth_cube;
  if (st.has_truth) {
    truth_cube = std::make_shared<io::CubeReader>(truth, io::Shape::square, long(files.size()));
    if (truth_cube->side() != st.setup.grid.n)
      throw std::invalid_argument("'" + truth + "': planes are " + std::to_string(truth_cube->side()) +
                                  " px, the intensities' are " + std::to_string(st.setup.grid.n));
  }
  const SensorSetup setup = st.setup;
  st.screen = [files, seeds, truth_cube, setup](int s, std::uint64_t* seed) {
    const std::string& f = files[std::size_t(s)];
    Measurement m;
    m.intensities = io::read_cube(f, io::Shape::square, long(setup.planes.size()));
    check_light(m.intensities, "'" + f + "'");
    if (truth_cube) {
      m.true_phase = truth_cube->read(s);
      m.true_field = pupil_field(setup, m.true_phase);
    }
    *seed = seeds[std::size_t(s)];
    return m;
  };
  return st;
}

SimulationWriter::SimulationWriter(const OutputFolder& out, const SensorSetup& s, int screens, int oversample)
    : out_(out), setup_(s), oversample_(oversample) {
  auto cards = setup_cards(s);
  cards.push_back({"BUNIT", std::string("rad"), "pupil phase at the detector pitch"});
  truth_ = std::make_unique<io::CubeWriter>(out.file("true_phase.fits"), s.grid.n, s.grid.n, screens, cards);
}

void SimulationWriter::add(int s, const Measurement& m, std::uint64_t seed) {
  auto cards = setup_cards(setup_);
  cards.push_back({"BUNIT", std::string("photons"), "per detector pixel"});
  cards.push_back({"OVERSAMP", long(oversample_), "truth oversampling K"});
  cards.push_back({"SEED", long(seed), "phase screen seed"});
  io::write_cube(out_.file(screen_file("intensities", s)), m.intensities, cards);
  truth_->write(m.true_phase);
}

void SimulationWriter::commit() { truth_->commit(); }

ReconstructionWriter::ReconstructionWriter(const OutputFolder& out, const SensorSetup& s, int screens,
                                           bool has_truth) {
  auto cards = setup_cards(s);
  const int n = s.grid.n;
  cards.push_back({"BUNIT", std::string("rad"), "wrapped pupil phase, (S, N, N)"});
  phase_ = std::make_unique<io::CubeWriter>(out.file("reconstructed_phase.fits"), n, n, screens, cards);
  if (!has_truth) return;
  cards.back() = {"BUNIT", std::string("rad"), "unwrapped pupil phase, zero mean"};
  unwrapped_ = std::make_unique<io::CubeWriter>(out.file("unwrapped_phase.fits"), n, n, screens, cards);
  cards.back() = {"BUNIT", std::string("rad"), "unwrapped - true, inner 95% pupil"};
  residual_ = std::make_unique<io::CubeWriter>(out.file("residual_phase.fits"), n, n, screens, cards);
}

void ReconstructionWriter::add(const GsResult& r, const Score* score) {
  phase_->write(r.phase);
  if (unwrapped_ && score) {
    unwrapped_->write(score->unwrapped_phase);
    residual_->write(score->residual_phase);
  }
}

void ReconstructionWriter::commit() {
  phase_->commit();
  if (unwrapped_) {
    unwrapped_->commit();
    residual_->commit();
  }
}

}  // namespace nlcwfs::app
