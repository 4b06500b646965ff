// Sensor: the sensor flags of simulate / reconstruct (options.hpp, plus the
// fixed engine's width flags, engine.hpp) as keywords, checked as the command
// checks them; simulate() and reconstruct() run the command's own code
// (screen_stream.hpp, job.hpp, engine.hpp) on numpy arrays, one screen at a
// time, without the GIL.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "apps/nlcwfs/engine.hpp"
#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/screen_stream.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "model/pupil.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/keyword_flags.hpp"

namespace nlcwfs::py {
namespace {

namespace pyb = pybind11;
using namespace pybind11::literals;

struct Sensor {
  // The flags' targets: the parser's options write into these, so they stay put.
  app::SensorOptions options;
  app::WidthFlags widths;
  std::unique_ptr<CLI::App> flags;
  SensorSetup setup;
  GsConfig gs;
  ScreenParams screen;  // on the fine grid (truth at --oversample)
};

struct Scored {
  Score score;
};

struct Reconstructed {
  SensorSetup setup;
  int oversample = 1;
  std::string engine;
  GsResult result;
  Image unwrapped;
  bool fixed = false;
  app::FixedStatus status;
};

std::unique_ptr<Sensor> make_sensor(const pyb::kwargs& kw) {
  auto s = std::make_unique<Sensor>();
  s->flags = std::make_unique<CLI::App>("nlcwfs.Sensor");
  app::add_sensor_flags(s->flags.get(), s->options);
  app::add_width_flags(s->flags.get(), s->widths);
  parse_keywords(*s->flags, keywords_of(kw));
  s->setup = s->options.setup();
  s->gs = s->options.gs();
  s->screen = s->options.screen_params();
  app::check_run_memory(s->setup, s->options.oversample, true);
  for (const auto& w : app::sensor_warnings(s->options, s->setup)) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
  return s;
}

// Screen s's seed, as the command numbers them (seed + s; its noise draw is s's too).
std::uint64_t seed_of(const Sensor& s, long long screen) {
  const std::uint64_t last = std::min<std::uint64_t>(app::kMaxScreens - 1, std::uint64_t(app::kMaxSeed) - s.options.seed);
  if (screen < 0 || std::uint64_t(screen) > last)
    throw std::invalid_argument("screen = " + std::to_string(screen) + ": allowed: 0 to " + std::to_string(last) +
                                " (fewer than " + std::to_string(app::kMaxScreens) +
                                " screens, and seed + screen <= 2^63 - 1)");
  return s.options.screen_seed(int(screen));
}

pyb::array_t<double> screen_of(const Sensor& s, long long screen) {
  const std::uint64_t seed = seed_of(s, screen);
  Image phase;
  {
    pyb::gil_scoped_release nogil;
    phase = make_phase_screen(s.screen, seed);
  }
  return to_numpy(std::move(phase));
}

pyb::array_t<double> simulate(const Sensor& s, const RealArray& phase, long long screen) {
  seed_of(s, screen);  // screen s's noise, as simulate numbers it
  const Image fine = image_from(phase, "phase");
  Measurement m;
  {
    pyb::gil_scoped_release nogil;
    m = app::measure_screen(s.options, s.setup, fine, int(screen));
  }
  return to_numpy(m.intensities);
}

void check_planes(const Sensor& s, const std::vector<Image>& planes) {
  const int n = s.setup.grid.n;
  const std::size_t p = s.setup.planes.size();
  const bool ok = planes.size() == p && planes[0].rows() == n && planes[0].cols() == n;
  if (!ok)
    throw std::invalid_argument("intensities: shape (" + std::to_string(planes.size()) + ", " +
                                (planes.empty() ? "0, 0" : std::to_string(planes[0].rows()) + ", " +
                                                               std::to_string(planes[0].cols())) +
                                "); allowed: (" + std::to_string(p) + ", " + std::to_string(n) + ", " +
                                std::to_string(n) + "), one N x N image per plane");
}

std::unique_ptr<Reconstructed> reconstruct(const Sensor& s, const RealArray& intensities, const std::string& engine,
                                           const std::optional<RealArray>& initial) {
  app::check_engine_options(engine, s.widths, initial ? "initial" : "");
  app::Simulation one;
  one.setup = s.setup;
  one.has_truth = false;
  Measurement m;
  m.intensities = planes_from(intensities, "intensities");
  check_planes(s, m.intensities);
  app::check_light(m.intensities, "intensities");
  one.screens.push_back(std::move(m));
  Field start;
  if (initial) {
    const Image phase = image_from(*initial, "initial");
    const int n = s.setup.grid.n;
    if (phase.rows() != n || phase.cols() != n)
      throw std::invalid_argument("initial: phase is " + std::to_string(phase.rows()) + " x " +
                                  std::to_string(phase.cols()) + ", the grid is " + std::to_string(n) + " x " +
                                  std::to_string(n));
    start = pupil_field(s.setup, phase);
  }
  auto out = std::make_unique<Reconstructed>();
  out->setup = s.setup;
  out->oversample = s.options.oversample;
  out->engine = engine;
  {
    pyb::gil_scoped_release nogil;
    app::Reconstruction r = engine == "fixed"
                                ? app::reconstruct_screens_fixed(one, s.gs, s.widths.widths, "")
                                : app::reconstruct_screens(one, s.gs, initial ? &start : nullptr, "");
    out->result = std::move(r.results[0]);
    out->fixed = !r.fixed.empty();
    if (out->fixed) out->status = r.fixed[0];
    out->unwrapped = unwrap_reconstruction(s.setup, out->result.phase);
  }
  return out;
}

std::unique_ptr<Scored> score(const Reconstructed& r, const RealArray& truth) {
  const Image fine = image_from(truth, "truth");
  const Grid fg = fine_grid(r.setup, r.oversample);
  if (fine.rows() != fg.n || fine.cols() != fg.n)
    throw std::invalid_argument("truth: phase is " + std::to_string(fine.rows()) + " x " +
                                std::to_string(fine.cols()) + "; allowed: the phase given to simulate, " +
                                std::to_string(fg.n) + " x " + std::to_string(fg.n) + " (the grid at --oversample " +
                                std::to_string(r.oversample) + ")");
  auto out = std::make_unique<Scored>();
  pyb::gil_scoped_release nogil;
  Measurement m;
  set_truth(m, r.setup, r.oversample, fine);
  out->score = score_reconstruction(r.setup, r.result, m);
  return out;
}

}  // namespace

void bind_sensor(pyb::module_& m) {
  pyb::class_<Scored>(m, "Score", "A reconstruction scored against the truth (model/evaluate.hpp).")
      .def_property_readonly("rms_wfe_nm", [](const Scored& s) { return s.score.rms_wfe_nm; },
                             "Residual WFE, nm RMS over the inner 95% of the pupil, piston removed (unwrapped)")
      .def_property_readonly("rms_wfe_wrapped_nm", [](const Scored& s) { return s.score.rms_wfe_wrapped_nm; },
                             "The same from the wrapped phase difference (free of unwrapping errors)")
      .def_property_readonly("strehl", [](const Scored& s) { return s.score.strehl; }, "Field-estimated Strehl")
      .def_property_readonly(
          "residual", [](pyb::object self) { return view_of(self.cast<const Scored&>().score.residual_phase, self); },
          "Unwrapped - truth, rad, piston removed over the inner pupil, 0 outside (N, N)");

  pyb::class_<Reconstructed>(m, "Reconstruction", "One reconstructed frame (Sensor.reconstruct).")
      .def_property_readonly(
          "phase", [](pyb::object self) { return view_of(self.cast<const Reconstructed&>().result.phase, self); },
          "Wrapped pupil phase, rad in (-pi, pi], 0 outside the pupil (N, N)")
      .def_property_readonly(
          "unwrapped", [](pyb::object self) { return view_of(self.cast<const Reconstructed&>().unwrapped, self); },
          "Unwrapped pupil phase, rad, zero mean over the pupil, 0 outside (N, N)")
      .def_property_readonly(
          "field", [](pyb::object self) { return view_of(self.cast<const Reconstructed&>().result.field, self); },
          "Pupil field estimate, complex (N, N)")
      .def_property_readonly("iterations", [](const Reconstructed& r) { return r.result.iterations; })
      .def_property_readonly("converged", [](const Reconstructed& r) { return r.result.converged; })
      .def_property_readonly("engine", [](const Reconstructed& r) { return r.engine; })
      .def_property_readonly(
          "saturations",
          [](const Reconstructed& r) -> pyb::object {
            return r.fixed ? pyb::object(pyb::int_(r.status.saturations)) : pyb::object(pyb::none());
          },
          "Fixed engine: the kernel's sticky saturation count; None for the double engine")
      .def_property_readonly(
          "detector_saturations",
          [](const Reconstructed& r) -> pyb::object {
            return r.fixed ? pyb::object(pyb::int_(r.status.detector_saturations)) : pyb::object(pyb::none());
          },
          "Fixed engine: detector words clamped at 65535; None for the double engine")
      .def_property_readonly("change_nm",
                             [](const Reconstructed& r) {
                               std::vector<double> c;
                               for (const GsStep& h : r.result.history) c.push_back(h.change_m * 1e9);
                               return c;
                             },
                             "RMS wavefront change of every iteration, nm")
      .def_property_readonly("time_s", [](const Reconstructed& r) { return r.result.seconds; })
      .def("score", &score, "truth"_a,
           "Residual WFE and Strehl against the truth: the phase given to simulate (the fine grid).");

  pyb::class_<Sensor>(m, "Sensor",
                      "An nlCWFS from the sensor flags of nlcwfs simulate / reconstruct as keywords "
                      "(diameter, wavelength, dr0, px_per_r0, n, planes, detector, oversample, seed, photons, "
                      "poisson, read_noise, tol, max_iter, pupil_amplitude, relax, start, escape_ratio, escape_relax, "
                      "fft, L0, l0, data_bits, coef_bits, cordic_iters).")
      .def(pyb::init(&make_sensor))
      .def("screen", &screen_of, "s"_a = 0,
           "Screen s of the run, as nlcwfs simulate makes it (seed + s), rad, on the fine grid (fine_n, fine_n).")
      .def("simulate", &simulate, "phase"_a, pyb::kw_only(), "screen"_a = 0,
           "Measurement-plane intensities (P, N, N), photons per pixel, of a pupil phase on the fine grid; "
           "`screen` numbers the noise draw as nlcwfs simulate does.")
      .def("reconstruct", &reconstruct, "intensities"_a, "engine"_a = "double", "initial"_a = pyb::none(),
           "The GS loop on intensities (P, N, N): engine \"double\" (model/) or \"fixed\" (hls/ C model); "
           "initial: a starting pupil phase (N, N), double engine only. The GIL is released while it runs.")
      .def_property_readonly(
          "pupil",
          [](const Sensor& s) {
            const Mask p = circular_mask(s.setup.grid, s.setup.diameter);
            pyb::array_t<bool> out({pyb::ssize_t(p.rows()), pyb::ssize_t(p.cols())});
            std::copy(p.data(), p.data() + p.size(), out.mutable_data());
            return out;
          },
          "The pupil mask on the detector grid (N, N), as the scores use it")
      .def_property_readonly("n", [](const Sensor& s) { return s.setup.grid.n; })
      .def_property_readonly("dx", [](const Sensor& s) { return s.setup.grid.dx; })
      .def_property_readonly("wavelength", [](const Sensor& s) { return s.setup.grid.wavelength; })
      .def_property_readonly("diameter", [](const Sensor& s) { return s.setup.diameter; })
      .def_property_readonly("r0", [](const Sensor& s) { return s.screen.r0; })
      .def_property_readonly("planes", [](const Sensor& s) { return s.setup.planes; })
      .def_property_readonly("detector_px", [](const Sensor& s) { return s.setup.detector_px; })
      .def_property_readonly("oversample", [](const Sensor& s) { return s.options.oversample; })
      .def_property_readonly("fine_n", [](const Sensor& s) { return s.screen.n; })
      .def_property_readonly("fine_dx", [](const Sensor& s) { return s.screen.dx; });
}

}  // namespace nlcwfs::py
