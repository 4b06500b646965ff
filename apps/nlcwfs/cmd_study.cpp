// nlcwfs study: the paper's design studies, each over the same seeded screens
// so that configurations are compared on equal turbulence.
//   planes     3, 4 and 5 plane sets built from the design distances
//   placement  Monte Carlo of random four-plane sets against the symmetric one
//   sampling   detector pixels per r0 (the grid follows the design calculator)
// Writes study.json and study.png into --out and prints a table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "apps/io/atomic_file.hpp"
#include "apps/io/png_plot.hpp"
#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/job.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "model/random.hpp"

namespace nlcwfs::app {
namespace {

struct StudyOptions {
  std::string kind;
  SensorOptions sensor;
  OutputOptions out;
  int trials = 200;
  std::string sampling = "2,3,4,5,6,8";
};

std::string join(const std::vector<double>& z) {
  std::string s;
  char buf[32];
  for (double v : z) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    s += (s.empty() ? "" : ",") + std::string(buf);
  }
  return s;
}

struct Outcome {
  std::string name;
  std::vector<double> planes;
  double x = 0;  // the study's abscissa (plane count, px per r0, trial)
  nlohmann::json metrics;
};

// Simulate and reconstruct the options' screens; the metrics summary.
nlohmann::json evaluate(const SensorOptions& o) {
  const Simulation sim = simulate_screens(o);
  const Reconstruction rec = reconstruct_screens(sim, o.gs());
  nlohmann::json m = metrics_json(sim, rec);
  m.erase("per_screen");
  return m;
}

// Z_near and Z_far: the design's, or those of a given symmetric four-plane set
// (the paper's 47 km and 180 km at D/r0 = 4, say).
std::pair<double, double> near_far(const SensorOptions& base) {
  if (base.planes.empty()) {
    const Design d = base.design();
    return {d.z_near, d.z_far};
  }
  const std::vector<double> z = parse_number_list("planes", base.planes);
  if (z.size() != 4)
    throw std::invalid_argument("planes '" + base.planes + "': a study takes none (the design's) or four planes (-Zn, +Zn, -Zf, +Zf)");
  double lo = std::fabs(z[0]), hi = lo;
  for (double v : z) lo = std::min(lo, std::fabs(v)), hi = std::max(hi, std::fabs(v));
  return {lo, hi};
}

std::vector<Outcome> study_planes(const SensorOptions& base) {
  const auto [zn, zf] = near_far(base);
  const double zm = 0.5 * (zn + zf);
  const std::vector<std::pair<std::string, std::vector<double>>> sets{
      {"3: -Zn +Zn +Zf", {-zn, zn, zf}},
      {"3: -Zn +Zn -Zf", {-zn, zn, -zf}},
      {"4: -Zn +Zn -Zf +Zf", {-zn, zn, -zf, zf}},
      {"5: 4 + +(Zn+Zf)/2", {-zn, zn, -zf, zf, zm}},
      {"5: 4 + -(Zn+Zf)/2", {-zn, zn, -zf, zf, -zm}},
  };
  std::vector<Outcome> out;
  Progress progress("plane set", int(sets.size()));
  for (const auto& [name, z] : sets) {
    SensorOptions o = base;
    o.planes = join(z);
    out.push_back({name, z, double(z.size()), evaluate(o)});
    progress.step();
  }
  return out;
}

// Random four-plane sets: two planes before and two after the pupil, each
// |z| uniform in [Z_near / 4, 1.5 Z_far], in a random loop order; the
// symmetric design first.
std::vector<Outcome> study_placement(const SensorOptions& base, int trials) {
  if (trials < 1 || trials > 100000)
    throw std::invalid_argument("trials = " + std::to_string(trials) + ": must be from 1 to 100000");
  const auto [zn, zf] = near_far(base);
  const std::vector<double> symmetric{-zn, zn, -zf, zf};
  GaussianRng rng(base.seed ^ 0x5eedULL);
  std::vector<Outcome> out;
  Progress progress("plane set", trials + 1);
  // Every set, the symmetric one too, runs on one grid and detector crop: those
  // that hold the farthest possible plane.
  const double lo = 0.25 * zn, hi = 1.5 * zf;
  SensorOptions widest = base;
  widest.planes = join({-hi, hi});
  const SensorSetup wide = widest.setup();
  auto with_planes = [&](const std::vector<double>& z) {
    SensorOptions o = base;
    o.planes = join(z);
    o.n = wide.grid.n;
    o.detector_px = wide.detector_px;
    return o;
  };
  out.push_back({"symmetric", symmetric, 0, evaluate(with_planes(symmetric))});
  progress.step();
  for (int t = 1; t <= trials; ++t) {
    std::vector<double> z;
    for (int k = 0; k < 4; ++k) z.push_back((k < 2 ? -1.0 : 1.0) * (lo + (hi - lo) * rng.uniform()));
    for (int k = 3; k > 0; --k) std::swap(z[k], z[int(rng.uniform() * (k + 1))]);  // Fisher-Yates
    out.push_back({"random " + std::to_string(t), z, double(t), evaluate(with_planes(z))});
    progress.step();
  }
  return out;
}

std::vector<Outcome> study_sampling(const SensorOptions& base, const std::string& list) {
  std::vector<Outcome> out;
  const std::vector<double> px = parse_number_list("sampling", list);
  Progress progress("sampling", int(px.size()));
  for (double p : px) {
    SensorOptions o = base;
    o.px_per_r0 = p;
    o.n = 0;  // the grid follows the design for each sampling
    o.detector_px = -1;
    char name[32];
    std::snprintf(name, sizeof name, "%g px/r0", p);
    out.push_back({name, o.setup().planes, p, evaluate(o)});
    progress.step();
  }
  return out;
}

void run_study(const StudyOptions& o) {
  OutputFolder folder(o.out.out);
  std::vector<Outcome> rows;
  if (o.kind == "planes")
    rows = study_planes(o.sensor);
  else if (o.kind == "placement")
    rows = study_placement(o.sensor, o.trials);
  else if (o.kind == "sampling")
    rows = study_sampling(o.sensor, o.sampling);
  else
    throw std::invalid_argument("study '" + o.kind + "': allowed: planes, placement, sampling");

  nlohmann::json j{{"study", o.kind}, {"screens", o.sensor.screens}, {"d_r0", o.sensor.d_r0}, {"rows", nlohmann::json::array()}};
  for (const Outcome& r : rows)
    j["rows"].push_back({{"name", r.name}, {"planes_m", r.planes}, {"x", r.x}, {"metrics", r.metrics}});
  if (o.kind == "placement") {
    const double s0 = rows[0].metrics["rms_wfe_nm"], n0 = rows[0].metrics["iterations"];
    int better = 0, better_both = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double s = rows[i].metrics["rms_wfe_nm"], n = rows[i].metrics["iterations"];
      better += s < s0;
      better_both += s < s0 && n < n0;
    }
    j["fraction_better_wfe"] = double(better) / double(rows.size() - 1);
    j["fraction_better_both"] = double(better_both) / double(rows.size() - 1);
  }

  // Picture: residual WFE per configuration (sorted for placement).
  io::Series wfe{"residual WFE", {}, {}}, strehl{"", {}, {}};
  std::vector<double> sorted;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    wfe.x.push_back(o.kind == "sampling" ? rows[i].x : double(i));
    wfe.y.push_back(rows[i].metrics["rms_wfe_nm"].get<double>());
  }
  std::vector<io::Series> series{wfe};
  std::string xlabel = o.kind == "sampling" ? "detector pixels per r0" : "configuration (see study.json rows)";
  if (o.kind == "placement") {
    std::vector<double> y(wfe.y.begin() + 1, wfe.y.end());
    std::sort(y.begin(), y.end());
    io::Series rank{"random sets, sorted", {}, y}, sym{"symmetric design", {}, {}};
    for (std::size_t i = 0; i < y.size(); ++i) rank.x.push_back(double(i + 1));
    sym.x = {1.0, double(std::max<std::size_t>(y.size(), 2))};
    sym.y = {wfe.y[0], wfe.y[0]};
    series = {rank, sym};
    xlabel = "rank of random four-plane set";
  }
  io::LinePlotOptions lp;
  lp.log_y = true;
  io::line_plot(folder.file("study.png"), series,
                {"Study: " + o.kind + " (D/r0 = " + std::to_string(int(o.sensor.d_r0)) + ", " +
                     std::to_string(o.sensor.screens) + " screens)",
                 xlabel, "residual WFE (nm RMS)", ""},
                lp);
  {
    io::AtomicFile f(folder.file("study.json"));
    std::ofstream os(f.temp_path());
    os << j.dump(2) << "\n";
    os.close();
    if (!os) throw std::runtime_error("cannot write study.json");
    f.commit();
  }
  folder.commit();

  if (o.out.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("study %s: D/r0 = %g, %d screen(s) per configuration\n", o.kind.c_str(), o.sensor.d_r0,
              o.sensor.screens);
  std::printf("  %-24s %12s %10s %10s\n", "configuration", "WFE (nm)", "Strehl", "iter");
  const std::size_t shown = o.kind == "placement" ? std::min<std::size_t>(rows.size(), 11) : rows.size();
  for (std::size_t i = 0; i < shown; ++i)
    std::printf("  %-24s %12.3f %10.4f %10.2f\n", rows[i].name.c_str(), rows[i].metrics["rms_wfe_nm"].get<double>(),
                rows[i].metrics["strehl"].get<double>(), rows[i].metrics["iterations"].get<double>());
  if (o.kind == "placement")
    std::printf("  random sets better than symmetric: %.2f%% on WFE, %.2f%% on WFE and iterations\n",
                100 * j["fraction_better_wfe"].get<double>(), 100 * j["fraction_better_both"].get<double>());
  std::printf("results in %s/\n", folder.target().c_str());
}

}  // namespace

void register_study(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* c = app.add_subcommand("study", "The paper's studies: plane number, placement, sampling");
  c->add_option("kind", o->kind, "planes, placement or sampling")->required();
  o->sensor.screens = 16;  // before the flags, so --help shows it
  add_sensor_flags(c, o->sensor);
  add_output_flags(c, o->out, "Output folder");
  add_integer(c, "--trials", o->trials, "placement: number of random four-plane sets", 1, 100000);
  add_list(c, "--sampling", o->sampling, "sampling: px per r0 values, comma-separated", Bounds::positive());
  o->out.out = "study";
  c->callback([o] { run_study(*o); });
}

}  // namespace nlcwfs::app
