// nlcwfs compare: the double reference (model/) and the fixed-point C model
// (hls/) on the same simulated screens. Prints a table (residual WFE of both,
// their difference, Strehl, iterations, saturations, the issue-4 target) and
// writes compare.json, compare.png (residual per screen, both engines) and
// compare_difference.png (fixed - double per screen, and the margin) into
// --out. With --sweep-bits: every built data/coefficient width and CORDIC
// iteration count over D/r0 = 4, 8 and oversampling 1, 4 (--dr0 or
// --oversample pick one value), sweep.json and, for data bits and CORDIC
// iterations, sweep_{bits,cordic}.png (mean residual over all screens),
// *_converged.png (over the screens where the double loop converged) and
// *_iterations.png (mean GS iterations).
#include <cstdio>
#include <fstream>
#include <iostream>

#include "apps/io/atomic_file.hpp"
#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/compare.hpp"
#include "apps/nlcwfs/compare_pictures.hpp"
#include "apps/nlcwfs/engine.hpp"

namespace nlcwfs::app {
namespace {

using nlohmann::json;

struct CompareOptions {
  SensorOptions sensor;
  OutputOptions out;
  WidthFlags widths;
  bool sweep = false;
  CLI::Option* dr0 = nullptr;
  CLI::Option* oversample = nullptr;
  // --pupil-amplitude, --relax, --escape-ratio, --start: refused with --sweep-bits
  CLI::Option* pupamp = nullptr;
  CLI::Option* relax = nullptr;
  CLI::Option* escape = nullptr;
  CLI::Option* start = nullptr;
};

void write_json(const OutputFolder& folder, const std::string& name, const json& j) {
  io::AtomicFile f(folder.file(name));
  std::ofstream os(f.temp_path());
  os << j.dump(2) << "\n";
  os.close();
  if (!os) throw std::runtime_error("cannot write '" + folder.file(name) + "'");
  f.commit();
}

void print_compare(const json& j) {
  const json &d = j["double"], &f = j["fixed"], &w = j["widths"];
  std::printf("compare: D/r0 = %g, N = %d, %zu planes, oversampling %d, %d screen(s) from seed %llu; fixed: %s\n",
              j["d_r0"].get<double>(), j["n"].get<int>(), j["planes_m"].size(), j["oversample"].get<int>(),
              j["screens"].get<int>(), j["seed"].get<unsigned long long>(),
              hls::widths_text({w["data_bits"], w["coef_bits"], w["cordic_iters"]}).c_str());
  std::printf("  %-26s %10s %10s %13s\n", "metric", "double", "fixed", "fixed-double");
  auto row = [&](const char* name, const char* key, const char* fmt, const char* dfmt) {
    const double a = d[key], b = f[key];
    std::printf("  %-26s ", name);
    std::printf(fmt, a);
    std::printf(" ");
    std::printf(fmt, b);
    std::printf(" ");
    std::printf(dfmt, b - a);
    std::printf("\n");
  };
  row("residual WFE (nm RMS)", "rms_wfe_nm", "%10.3f", "%+13.3f");
  row("  wrapped (nm RMS)", "rms_wfe_wrapped_nm", "%10.3f", "%+13.3f");
  row("Strehl (field)", "strehl", "%10.4f", "%+13.4f");
  row("iterations (mean)", "iterations", "%10.2f", "%+13.2f");
  std::printf("  %-26s %7d/%-2d %7d/%-2d\n", "converged", d["converged"].get<int>(), j["screens"].get<int>(),
              f["converged"].get<int>(), j["screens"].get<int>());
  std::printf("  %-26s %10s %10ld\n", "saturations (kernel)", "-", j["saturations"].get<long>());
  std::printf("  %-26s %10s %10ld\n", "detector words clamped", "-", j["detector_saturations"].get<long>());
  std::printf("  %-26s %10.3f %10.3f\n", "time (s, all screens)", d["time_s"].get<double>(), f["time_s"].get<double>());
  std::printf("  %-26s %10s %10.0f\n", "cycles per frame (mean)", "-", f["cycles"].get<double>());
  std::printf("  target fixed <= double + max(0.5 nm, 5%%) = %.3f nm: %s\n", j["allowed_nm"].get<double>(),
              j["within_target"].get<bool>() ? "met" : "MISSED");
  const json& b = j["double_converged"];
  if (b["screens"].get<int>() > 0)
    std::printf("  on the %d screen(s) where double converged (fixed: %d): double %.3f, fixed %.3f, "
                "allowed %.3f nm: %s\n",
                b["screens"].get<int>(), b["fixed_converged"].get<int>(), b["double_rms_wfe_nm"].get<double>(),
                b["fixed_rms_wfe_nm"].get<double>(), b["allowed_nm"].get<double>(),
                b["within_target"].get<bool>() ? "met" : "MISSED");
  else
    std::printf("  no screen converged in the double engine\n");
  std::printf("  per screen:  %6s %10s %10s %9s %8s %6s\n", "seed", "double nm", "fixed nm", "diff nm", "iter d/f",
              "sat");
  for (const json& e : j["per_screen"])
    std::printf("               %6llu %10.3f %10.3f %+9.3f %4d/%-3d %6ld\n", e["seed"].get<unsigned long long>(),
                e["double"]["rms_wfe_nm"].get<double>(), e["fixed"]["rms_wfe_nm"].get<double>(),
                e["difference_nm"].get<double>(), e["double"]["iterations"].get<int>(),
                e["fixed"]["iterations"].get<int>(), e["fixed"]["saturations"].get<long>());
}

void print_sweep(const json& j) {
  std::printf("compare --sweep-bits: %zu configuration(s), %d screen(s) each from seed %llu\n",
              j["configurations"].size(), j["screens"].get<int>(), j["seed"].get<unsigned long long>());
  for (const json& c : j["configurations"]) {
    const json& d = c["double"];
    std::printf("%s, N = %d: double %.3f nm, Strehl %.4f, %.2f iterations, %d converged\n", config_text(c).c_str(),
                c["n"].get<int>(), d["rms_wfe_nm"].get<double>(), d["strehl"].get<double>(),
                d["iterations"].get<double>(), d["converged"].get<int>());
    const json& c0 = c["runs"][0]["double_converged"];
    if (c0["screens"].get<int>() > 0)
      std::printf("  on the %d screen(s) where double converged: double %.3f nm (columns 'conv. screens')\n",
                  c0["screens"].get<int>(), c0["double_rms_wfe_nm"].get<double>());
    std::printf("  %4s %4s %6s | %10s %9s %8s %6s %5s %6s %6s | %10s %9s %6s\n", "data", "coef", "cordic", "fixed nm",
                "diff nm", "Strehl", "iter", "conv", "sat", "target", "conv. nm", "diff nm", "target");
    for (const json& r : c["runs"]) {
      const json& v = r["double_converged"];
      const bool any = v["screens"].get<int>() > 0;
      std::printf("  %4d %4d %6d | %10.3f %+9.3f %8.4f %6.2f %5d %6ld %6s | ", r["data_bits"].get<int>(),
                  r["coef_bits"].get<int>(), r["cordic_iters"].get<int>(), r["rms_wfe_nm"].get<double>(),
                  r["difference_nm"].get<double>(), r["strehl"].get<double>(), r["iterations"].get<double>(),
                  r["converged"].get<int>(), r["saturations"].get<long>(),
                  r["within_target"].get<bool>() ? "met" : "MISSED");
      if (any)
        std::printf("%10.3f %+9.3f %6s\n", v["fixed_rms_wfe_nm"].get<double>(), v["difference_nm"].get<double>(),
                    v["within_target"].get<bool>() ? "met" : "MISSED");
      else
        std::printf("%10s %9s %6s\n", "-", "-", "-");
    }
  }
}

// --sweep-bits: every built width over the (D/r0, oversampling) grid.
void run_sweep_command(const CompareOptions& o) {
  if (o.widths.given())
    throw std::invalid_argument(o.widths.given_name() +
                                ": not used with --sweep-bits (the sweep runs every built width); allowed: one or the "
                                "other");
  // The width sweep's kernels have no GS variant units: the sweep runs the
  // plain loop on both engines (docs/usage.md, "compare").
  if (o.pupamp->count() > 0 || o.relax->count() > 0 || o.escape->count() > 0 || o.start->count() > 0)
    throw std::invalid_argument(std::string(o.pupamp->count() > 0   ? "--pupil-amplitude"
                                            : o.relax->count() > 0  ? "--relax"
                                            : o.escape->count() > 0 ? "--escape-ratio"
                                                                    : "--start") +
                                ": not used with --sweep-bits (the sweep runs the plain loop: its kernels have no "
                                "GS variant units); allowed: one or the other");
  SensorOptions plain = o.sensor;
  plain.pupil_amplitude = "off";
  plain.relax = 1.0;
  plain.escape_ratio = 0.0;
  plain.start = "flat";
  std::vector<double> d_r0s{4, 8};
  std::vector<int> ks{1, 4};
  if (o.dr0->count() > 0) d_r0s = {o.sensor.d_r0};
  if (o.oversample->count() > 0) ks = {o.sensor.oversample};
  OutputFolder folder(o.out.out);
  const json j = run_sweep(plain, d_r0s, ks);
  bool any_converged = false;
  for (const json& c : j["configurations"]) any_converged = any_converged || c["double"]["converged"].get<int>() > 0;
  for (const bool cordic : {false, true}) {
    const std::string stem = cordic ? "sweep_cordic" : "sweep_bits";
    plot_sweep(folder.file(stem + ".png"), j, cordic, SweepStat::wfe);
    plot_sweep(folder.file(stem + "_iterations.png"), j, cordic, SweepStat::iterations);
    if (any_converged) plot_sweep(folder.file(stem + "_converged.png"), j, cordic, SweepStat::wfe_converged);
  }
  if (!any_converged)
    std::cerr << "nlcwfs: warning: no screen converged in the double engine: sweep_*_converged.png not written\n";
  write_json(folder, "sweep.json", j);
  folder.commit();
  if (o.out.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_sweep(j);
    std::printf("results in %s/\n", folder.target().c_str());
  }
}

// One configuration, the given widths.
void run_compare(const CompareOptions& o) {
  const GsConfig gs = o.sensor.gs();
  check_fixed_supported(o.sensor.setup().grid.n, o.widths.widths, gs);  // before any simulation work
  OutputFolder folder(o.out.out);
  const Simulation sim = simulate_screens(o.sensor);
  const Reconstruction dbl = reconstruct_screens(sim, gs);
  const Reconstruction fix = reconstruct_screens_fixed(sim, gs, o.widths.widths);
  const json j = compare_json(o.sensor, sim, dbl, fix);
  plot_compare(folder.file("compare.png"), j);
  plot_difference(folder.file("compare_difference.png"), j);
  write_json(folder, "compare.json", j);
  folder.commit();
  if (o.out.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_compare(j);
    std::printf("results in %s/\n", folder.target().c_str());
  }
}

}  // namespace

void register_compare(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand("compare", "Double against fixed point on the same simulated screens");
  o->sensor.screens = 16;
  add_sensor_flags(c, o->sensor);
  add_output_flags(c, o->out, "Output folder");
  add_width_flags(c, o->widths);
  c->add_flag("--sweep-bits", o->sweep,
              "Sweep every built data width and CORDIC iteration count over D/r0 = 4, 8 and oversampling 1, 4 "
              "(--dr0, --oversample: only that value)");
  o->dr0 = c->get_option("--dr0");
  o->oversample = c->get_option("--oversample");
  o->pupamp = c->get_option("--pupil-amplitude");
  o->relax = c->get_option("--relax");
  o->escape = c->get_option("--escape-ratio");
  o->start = c->get_option("--start");
  o->out.out = "compare";
  c->callback([o] { o->sweep ? run_sweep_command(*o) : run_compare(*o); });
}

}  // namespace nlcwfs::app
