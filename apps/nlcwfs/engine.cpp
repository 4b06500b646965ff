// The fixed-point engine of the nlcwfs command (engine.hpp): the checks that
// name what this build supports, and the per-screen loop around
// hls::reconstruct_fixed with the same scoring as the double engine.
#include "apps/nlcwfs/engine.hpp"

#include <algorithm>
#include <stdexcept>

#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "hls/host/host_run.hpp"
#include "model/field.hpp"

namespace nlcwfs::app {

bool WidthFlags::given() const { return !given_name().empty(); }

std::string WidthFlags::given_name() const {
  for (const CLI::Option* o : {data, coef, cordic})
    if (o && o->count() > 0) return o->get_name();
  return "";
}

void add_width_flags(CLI::App* c, WidthFlags& w) {
  // The built widths are checked later (check_fixed_supported); here the kind and a sane range.
  w.data = add_integer(c, "--data-bits", w.widths.data_bits, "Fixed engine: data word, bits (built widths only)", 1, 1024);
  w.coef = add_integer(c, "--coef-bits", w.widths.coef_bits, "Fixed engine: coefficient word, bits (built widths only)",
                       1, 1024);
  w.cordic = add_integer(c, "--cordic-iters", w.widths.cordic_iters, "Fixed engine: CORDIC iterations (built only)", 1,
                         1024);
}

void check_engine(const std::string& engine) {
  if (engine != "double" && engine != "fixed")
    throw std::invalid_argument("engine '" + engine + "': allowed: double, fixed");
}

void check_engine_options(const std::string& engine, const WidthFlags& w, const std::string& initial_label) {
  check_engine(engine);
  const bool fixed = engine == "fixed";
  if (!fixed && w.given())
    throw std::invalid_argument(w.given_name() + " sets a fixed-point width: it needs --engine fixed");
  if (fixed && !initial_label.empty())
    throw std::invalid_argument(initial_label +
                                ": the fixed engine always starts from a flat phase; allowed with --engine double");
}

namespace {

void check_plain_supported(int n, const hls::FixedWidths& w) {
  if (hls::supported(n, w)) return;
  std::string sizes;
  for (int s : hls::supported_sizes())
    if (hls::supported(s, w)) sizes += (sizes.empty() ? "" : ", ") + std::to_string(s);
  std::string at_n;
  for (const hls::FixedWidths& o : hls::supported_widths())
    if (hls::supported(n, o))
      at_n += (at_n.empty() ? "" : ", ") + std::to_string(o.data_bits) + "/" + std::to_string(o.coef_bits) + "/" +
              std::to_string(o.cordic_iters);
  std::string all;
  for (int s : hls::supported_sizes()) all += (all.empty() ? "" : ", ") + std::to_string(s);
  std::string msg;
  if (at_n.empty()) {
    msg = "fixed engine: no kernel built for n = " + std::to_string(n) + "; allowed n: " + all +
          " (set --n, or --dr0 / --px-per-r0 so that the design's n is one of them)";
    if (sizes != all)
      msg += "; " + hls::widths_text(w) + (sizes.empty() ? " is built at no n" : " is built for n = " + sizes);
  } else {
    msg = "fixed engine: no kernel built for n = " + std::to_string(n) + " with " + hls::widths_text(w) +
          "; allowed at n = " + std::to_string(n) + " (--data-bits/--coef-bits/--cordic-iters): " + at_n;
    if (!sizes.empty()) msg += "; " + hls::widths_text(w) + " is built for n = " + sizes;
  }
  throw std::invalid_argument(msg);
}

}  // namespace

void check_kernel_method(const GsConfig& gs, const std::string& who) {
  try {
    if (gs.escape_ratio != 0.0) hls::KernelConfig::escape_shift_of(gs.escape_ratio);  // throws for another q
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + ": " + e.what());
  }
}

void check_fixed_supported(int n, const hls::FixedWidths& w, const GsConfig& gs) {
  check_kernel_method(gs, "fixed engine");
  check_plain_supported(n, w);
  if (hls::needs_variant_units(gs) && !hls::find_instance(n, w, true))
    throw std::invalid_argument("fixed engine: the GS variants (--pupil-amplitude " +
                                std::string(gs.pupil_amplitude ? "on" : "off") + ", --relax " +
                                format_g(gs.amplitude_relax) + ", --escape-ratio " + format_g(gs.escape_ratio) +
                                ", --start " + (gs.start == GsStart::flat ? "flat" : "tilt") + ") are built at the default widths only (18/18/16), not with " +
                                hls::widths_text(w) +
                                "; allowed: the default widths, or --pupil-amplitude off --relax 1 --escape-ratio 0 "
                                "--start flat (the plain loop)");
}

Reconstruction reconstruct_screens_fixed(const Simulation& sim, const GsConfig& gs, const hls::FixedWidths& w,
                                         const std::string& progress_label) {
  check_fixed_supported(sim.setup.grid.n, w, gs);
  Reconstruction out;
  out.engine = "fixed";
  out.data_bits = w.data_bits;
  out.coef_bits = w.coef_bits;
  out.cordic_iters = w.cordic_iters;
  Progress progress(progress_label, progress_label.empty() ? 0 : int(sim.screens.size()));
  for (const Measurement& m : sim.screens) {
    const hls::FixedOutcome f = hls::reconstruct_fixed(sim.setup, gs, m.intensities, w);
    out.results.push_back(hls::as_gs_result(f));
    out.fixed.push_back({f.saturations, f.detector_saturations, f.cycles, f.cycles_model, f.gain});
    if (sim.has_truth) out.scores.push_back(score_reconstruction(sim.setup, out.results.back(), m));
    if (!progress_label.empty()) progress.step();
  }
  return out;
}

}  // namespace nlcwfs::app
