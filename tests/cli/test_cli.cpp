// Tests of the `nlcwfs` command: the real binary (NLCWFS_EXE) is run with
// posix_spawn in a fresh scratch folder per test, stdout and stderr captured
// to files beside that folder, and the exit code, the messages and the files
// written are checked against the contract in README.md and docs/usage.md:
// 0 on success, 2 on bad usage or bad input with a message on stderr that
// names the bad value, 1 on a failure while running; output files appear whole
// or not at all (no output and no *.partial-* leftovers after a failure).
//
// Configurations are small (oversampling 1 or 2, a few GS iterations) so the
// whole file runs in a few seconds. Set NLCWFS_KEEP_TEST_FILES=1 to keep the
// scratch folders (their paths are printed).
#include <fitsio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "apps/io/fits.hpp"
#include "cli_test_util.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs;
using namespace nlcwfs::cli_test;
using nlohmann::json;

namespace {

// The built-in default (README): D = 0.5 m, 532 nm, D/r0 = 8, 4 px per r0.
constexpr double kD = 0.5, kLambda = 532e-9, kR0 = kD / 8.0;
constexpr double kZT = 2.0 * kR0 * kR0 / kLambda;    // 14685.15 m, the Talbot distance of r0
constexpr double kZFar = 0.106 * kD * kD / kLambda;   // 49812.03 m
constexpr double kZNear = kZFar / 2.8284271247461903;  // Z_far / 2^(3/2) = 17611.21 m (model/design.hpp)

// Fast settings for commands that simulate and reconstruct.
const std::vector<std::string> kFast{"--oversample", "1", "--max-iter", "5"};

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// `args` with the fast settings appended.
std::vector<std::string> fast(const std::vector<std::string>& args) { return cat(args, kFast); }

std::string join(const std::vector<std::string>& args) {
  std::string s = "nlcwfs";
  for (const auto& a : args) s += " " + a;
  return s;
}

class Cli : public ScratchFolderTest {
 protected:
  Cli() : ScratchFolderTest("nlcwfs_test_cli") {}
  void SetUp() override {
    ScratchFolderTest::SetUp();
    if (HasFatalFailure()) return;
    work_ = dir_ / "work";
    fs::create_directory(work_);
  }

  // Run nlcwfs with `args` in the scratch folder. `env` entries NAME=VALUE
  // override the environment; FFTW wisdom is off unless a test sets it, so
  // no test touches the user's cache.
  Result run(const std::vector<std::string>& args, std::vector<std::string> env = {}) {
    env.insert(env.begin(), "NLCWFS_FFTW_WISDOM=none");
    return run_nlcwfs(args, work_, dir_ / "stdout", dir_ / "stderr", env);
  }

  // Run and expect exit 0; returns the result (a failure prints stderr).
  Result ok(const std::vector<std::string>& args, std::vector<std::string> env = {}) {
    Result r = run(args, std::move(env));
    EXPECT_EQ(r.rc, 0) << join(args) << "\nstderr: " << r.err;
    return r;
  }

  // Bad input: exit 2, `part` in the message on stderr, and the scratch
  // folder exactly as it was (no output, no *.partial-* leftovers).
  void expect_bad(const std::vector<std::string>& args, const std::string& part, int rc = 2) {
    SCOPED_TRACE(join(args));
    const std::set<std::string> before = tree();
    const Result r = run(args);
    EXPECT_EQ(r.rc, rc) << "stderr: " << r.err;
    EXPECT_TRUE(contains(r.err, part)) << "stderr should name '" << part << "': " << r.err;
    EXPECT_EQ(tree(), before) << "files left behind";
  }

  // Every path under the scratch folder, relative; fails on any *.partial-*.
  std::set<std::string> tree() const {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(work_)) {
      const std::string rel = fs::relative(e.path(), work_).string();
      EXPECT_FALSE(contains(rel, ".partial-")) << "leftover " << rel;
      names.insert(rel);
    }
    return names;
  }

  std::string path(const std::string& name) const { return (work_ / name).string(); }
  std::string bytes(const std::string& name) const { return slurp(work_ / name); }

  fs::path work_;
};

// A smooth field of unit amplitude inside a disc, zero outside.
Field test_field(int n) {
  Field f = Field::Zero(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double r = std::hypot(x - n / 2, y - n / 2);
      if (r < n / 4.0) f(y, x) = std::polar(1.0, 0.3 * std::sin(0.2 * x) + 0.1 * y);
    }
  return f;
}

// Set one sample of plane `plane` of an existing float64 FITS to NaN,
// keeping its header (cfitsio directly: our writer refuses NaN).
void poison_fits(const std::string& path, long plane, long index) {
  fitsfile* f = nullptr;
  int status = 0;
  fits_open_diskfile(&f, path.c_str(), READWRITE, &status);
  long axes[3] = {1, 1, 1};
  int naxis = 0;
  fits_get_img_param(f, 3, nullptr, &naxis, axes, &status);
  const double nan = std::nan("");
  fits_write_img(f, TDOUBLE, 1 + plane * axes[0] * axes[1] + index, 1, const_cast<double*>(&nan), &status);
  fits_close_file(f, &status);
  ASSERT_EQ(status, 0) << "cfitsio status writing " << path;
}

bool is_png(const std::string& bytes) { return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

// ---------------------------------------------------------------- usage

const std::vector<std::string> kSubcommands{"design",      "screen", "propagate", "simulate",
                                            "reconstruct", "run",    "study",     "compare"};

TEST_F(Cli, EveryHelpExitsZeroAndListsItsFlags) {
  Result top = ok({"--help"});
  for (const auto& s : kSubcommands) EXPECT_TRUE(contains(top.out, s)) << "top-level help lacks " << s;
  const std::vector<std::pair<std::string, std::string>> flag{
      {"design", "--px-per-r0"}, {"screen", "--r0"},    {"propagate", "--z"},  {"simulate", "--planes"},
      {"reconstruct", "--in"},   {"run", "--max-iter"}, {"study", "--trials"}, {"compare", "--data-bits"}};
  for (const auto& [s, f] : flag) {
    const Result r = ok({s, "--help"});
    EXPECT_TRUE(contains(r.out, f)) << s << " --help lacks " << f << ":\n" << r.out;
    EXPECT_TRUE(contains(r.out, "--help")) << r.out;
  }
  EXPECT_EQ(tree(), std::set<std::string>{});
}

TEST_F(Cli, UnknownFlagOrSubcommandExitsTwo) {
  // Required arguments are given: CLI11 reports a missing one first.
  for (const auto& s : kSubcommands)
    expect_bad(s == "propagate" ? std::vector<std::string>{s, "--in", "f", "--z", "1", "--dx", "1", "--no-such-flag"}
               : s == "study"   ? std::vector<std::string>{s, "planes", "--no-such-flag"}
                                : std::vector<std::string>{s, "--no-such-flag"},
               "--no-such-flag");
  expect_bad({"study", "no-such-study", "--out", "o"}, "'no-such-study'");
  expect_bad({"--no-such-flag"}, "");
  expect_bad({}, "subcommand");
  expect_bad({"no-such-command"}, "unknown subcommand 'no-such-command'");
  expect_bad({"design", "--dr0"}, "--dr0");                    // a flag without its value
  expect_bad({"design", "--dr0", "eight"}, "eight");           // a value CLI11 cannot convert
  expect_bad({"propagate", "--z", "1", "--dx", "1"}, "--in");  // a required flag missing
}

// ---------------------------------------------------------------- bad input

TEST_F(Cli, BadPlanesExitTwoNamingThePlane) {
  for (const std::string cmd : {"simulate", "reconstruct", "run"}) {
    expect_bad(fast({cmd, "--planes", "0,20000", "--out", "o"}), "z = 0");
    expect_bad(fast({cmd, "--planes", "-1e4,1e4,-1e4", "--out", "o"}), "both at z = -10000");
    expect_bad(fast({cmd, "--planes", "-1e4,1e4,abc", "--out", "o"}), "'abc'");
  }
  expect_bad({"simulate", "--planes", "20000,", "--out", "o"}, "item 2");
  expect_bad({"simulate", "--planes", "2e4,nan", "--out", "o"}, "'nan'");
}

TEST_F(Cli, BadOpticsExitTwoNamingTheValue) {
  expect_bad(fast({"simulate", "--wavelength", "0", "--out", "o"}), "wavelength = 0");
  expect_bad(fast({"simulate", "--wavelength", "-5e-07", "--out", "o"}), "wavelength = -5e-07");
  expect_bad(fast({"reconstruct", "--dr0", "0", "--out", "o"}), "--dr0 = 0");
  expect_bad(fast({"run", "--dr0", "-3", "--out", "o"}), "--dr0 = -3");
  expect_bad(fast({"simulate", "--diameter", "0", "--out", "o"}), "diameter = 0");
  expect_bad(fast({"simulate", "--px-per-r0", "0", "--out", "o"}), "px-per-r0 = 0");
  expect_bad({"design", "--wavelength", "-1e-06"}, "wavelength = -1e-06");
  expect_bad({"design", "--dr0", "0"}, "--dr0 = 0");
  expect_bad({"design", "--to-diameters", "1,x"}, "'x'");
  expect_bad({"screen", "--r0", "0", "--out", "s.fits"}, "r0 = 0");
  expect_bad({"screen", "--n", "63", "--out", "s.fits"}, "n = 63");
  expect_bad({"screen", "--L0", "-1", "--out", "s.fits"}, "L0 = -1");
}

TEST_F(Cli, GridTooSmallExitsTwoNamingN) {
  // The default pupil is 32 px; the grid needs a margin around it.
  expect_bad(fast({"simulate", "--n", "32", "--out", "o"}), "n = 32");
  expect_bad(fast({"reconstruct", "--n", "16", "--out", "o"}), "16");
  expect_bad(fast({"simulate", "--n", "33", "--out", "o"}), "n = 33");
  expect_bad(fast({"simulate", "--detector", "1000", "--out", "o"}), "1000");
}

TEST_F(Cli, BadLoopAndRunSettingsExitTwo) {
  expect_bad({"reconstruct", "--max-iter", "0", "--oversample", "1", "--out", "o"}, "max-iter = 0");
  expect_bad(fast({"reconstruct", "--tol", "-1", "--out", "o"}), "tol = -1");
  expect_bad(fast({"reconstruct", "--fft", "fft3", "--out", "o"}), "'fft3'");
  expect_bad({"simulate", "--oversample", "0", "--out", "o"}, "oversample = 0");
  expect_bad(fast({"simulate", "--screens", "0", "--out", "o"}), "screens = 0");
  expect_bad(fast({"simulate", "--photons", "-5", "--out", "o"}), "photons = -5");
  expect_bad(fast({"simulate", "--read-noise", "-1", "--out", "o"}), "--read-noise = -1");
  expect_bad(fast({"reconstruct", "--engine", "fpga", "--out", "o"}), "'fpga'");
  expect_bad({"propagate", "--in", "f.fits", "--z", "nan", "--dx", "1e-3", "--out", "g.fits"}, "--z = 'nan'");
}

TEST_F(Cli, PropagateRefusesBadFieldFiles) {
  const int n = 32;
  Image image = Image::Constant(n, n, 1.0);
  io::write_image(path("image.fits"), image);
  expect_bad({"propagate", "--in", "image.fits", "--z", "10", "--dx", "1e-3", "--out", "g.fits"}, "(32, 32)");
  io::write_cube(path("three.fits"), {image, image, image});
  expect_bad({"propagate", "--in", "three.fits", "--z", "10", "--dx", "1e-3", "--out", "g.fits"}, "(3, 32, 32)");
  io::write_field(path("nan.fits"), test_field(n));
  poison_fits(path("nan.fits"), 1, 5 * n + 7);
  expect_bad({"propagate", "--in", "nan.fits", "--z", "10", "--dx", "1e-3", "--out", "g.fits"}, "NaN");
  expect_bad({"propagate", "--in", "missing.fits", "--z", "10", "--dx", "1e-3", "--out", "g.fits"}, "missing.fits");
  // Bad optics for a good field.
  io::write_field(path("f.fits"), test_field(n));
  expect_bad({"propagate", "--in", "f.fits", "--z", "10", "--dx", "0", "--out", "g.fits"}, "dx = 0");
  expect_bad({"propagate", "--in", "f.fits", "--z", "10", "--dx", "-2e-05", "--out", "g.fits"}, "dx = -2e-05");
  expect_bad({"propagate", "--in", "f.fits", "--z", "10", "--dx", "1e-3", "--wavelength", "-5e-07", "--out", "g.fits"},
             "wavelength = -5e-07");
}

TEST_F(Cli, ReconstructRefusesBadSimulationFolders) {
  ok({"simulate", "--oversample", "1", "--out", "sim"});

  // A NaN in plane 3: found after the output folder was started, which must vanish.
  fs::copy(path("sim"), path("nan"));
  poison_fits(path("nan/intensities_s000.fits"), 2, 64 * 128 + 64);
  expect_bad({"reconstruct", "--in", "nan", "--out", "rec", "--max-iter", "2"}, "NaN");

  // The header says three planes, the cube holds four.
  fs::copy(path("sim"), path("three"));
  set_fits_key(path("three/intensities_s000.fits"), "NPLANES", 3L);
  expect_bad({"reconstruct", "--in", "three", "--out", "rec", "--max-iter", "2"}, "'NPLANES' = 3");

  // A truth cube of the wrong shape (2-D instead of (S, N, N)).
  fs::copy(path("sim"), path("flat"));
  fs::remove(path("flat/true_phase.fits"));
  io::write_image(path("flat/true_phase.fits"), Image::Zero(128, 128));
  expect_bad({"reconstruct", "--in", "flat", "--out", "rec", "--max-iter", "2"}, "true_phase.fits");

  expect_bad({"reconstruct", "--in", "nowhere", "--out", "rec"}, "nowhere");
  fs::create_directory(path("empty"));
  expect_bad({"reconstruct", "--in", "empty", "--out", "rec"}, "intensities_s");

  // A failing run leaves an existing output folder as it was.
  fs::create_directory(path("rec"));
  std::ofstream(path("rec/keep.txt")) << "mine\n";
  expect_bad({"reconstruct", "--in", "nan", "--out", "rec", "--max-iter", "2"}, "NaN");
  EXPECT_EQ(bytes("rec/keep.txt"), "mine\n");
}

TEST_F(Cli, BadConfigExitsTwoNamingTheKey) {
  std::ofstream(path("bad.json")) << R"({"max-iter": 3, "no-such-key": 1})";
  expect_bad({"reconstruct", "--config", "bad.json", "--out", "o"}, "'no-such-key'");
  std::ofstream(path("bad.toml")) << "max-iter = 3\nno-such-key = 1\n";
  expect_bad({"simulate", "--config", "bad.toml", "--out", "o"}, "'no-such-key'");
  std::ofstream(path("kind.json")) << R"({"seed": {"a": 1}})";
  expect_bad({"simulate", "--config", "kind.json", "--out", "o"}, "'seed'");
  std::ofstream(path("value.toml")) << "oversample = 1\ndr0 = -2.0\n";
  expect_bad({"simulate", "--config", "value.toml", "--out", "o"}, "config 'value.toml': dr0 = -2");
  std::ofstream(path("syntax.json")) << R"({"max-iter": 3,)";
  expect_bad({"simulate", "--config", "syntax.json", "--out", "o"}, "syntax.json");
  std::ofstream(path("c.yaml")) << "seed: 1\n";
  expect_bad({"simulate", "--config", "c.yaml", "--out", "o"}, "c.yaml");
  expect_bad({"simulate", "--config", "absent.json", "--out", "o"}, "absent.json");
  // screen takes no --planes: a key of another subcommand is refused.
  std::ofstream(path("other.json")) << R"({"planes": [1000, 2000]})";
  expect_bad({"screen", "--config", "other.json", "--out", "s.fits"}, "'planes'");
}

TEST_F(Cli, FailureWhileRunningExitsOneAndLeavesNothing) {
  // The folder of the output file does not exist: not bad input, a failed write.
  expect_bad({"screen", "--n", "16", "--out", "no/such/dir/s.fits"}, "no/such/dir/s.fits", 1);
}

// ---------------------------------------------------------------- good paths

TEST_F(Cli, DesignJsonGivesTheDefaultDesign) {
  const Result r = ok({"design", "--json"});
  const json j = json::parse(r.out);
  EXPECT_NEAR(j.at("z_near_m").get<double>(), kZNear, 1e-9 * kZNear);
  EXPECT_NEAR(j.at("z_near_m").get<double>(), 17611.21, 0.01);
  EXPECT_EQ(j.at("z_near_rule"), "Z_far/2^(3/2)");
  EXPECT_NEAR(j.at("z_talbot_m").get<double>(), kZT, 1e-9 * kZT);
  EXPECT_NEAR(j.at("z_far_m").get<double>(), kZFar, 1e-9 * kZFar);
  EXPECT_NEAR(j.at("z_far_m").get<double>(), 49812.03, 0.01);
  EXPECT_DOUBLE_EQ(j.at("dx_m").get<double>(), 0.015625);
  EXPECT_EQ(j.at("n").get<int>(), 128);
  const std::vector<double> planes = j.at("planes_m");
  ASSERT_EQ(planes.size(), 4u);
  // Loop order, far planes first: +Z_far, -Z_far, +Z_near, -Z_near.
  EXPECT_DOUBLE_EQ(planes[0], j["z_far_m"].get<double>());
  EXPECT_DOUBLE_EQ(planes[3], -j["z_near_m"].get<double>());
  // Same Fresnel number at D = 1 m: distances scale with D^2.
  bool found = false;
  for (const auto& row : j.at("conversion"))
    if (row.at("diameter_m").get<double>() == 1.0) {
      found = true;
      EXPECT_NEAR(row.at("z_near_m").get<double>(), 4.0 * kZNear, 1e-6);
    }
  EXPECT_TRUE(found) << "no D = 1 m row in " << j.at("conversion").dump();

  // Z_T = 2 r0^2 / lambda: twice D/r0, a quarter of the distance, and at
  // D/r0 = 16 Z_near is capped at 4 Z_T, the default's Z_T again.
  const json j16 = json::parse(ok({"design", "--json", "--dr0", "16"}).out);
  EXPECT_NEAR(j16.at("z_talbot_m").get<double>(), kZT / 4.0, 1e-6);
  EXPECT_NEAR(j16.at("z_near_m").get<double>(), kZT, 1e-6);
  EXPECT_EQ(j16.at("z_near_rule"), "4 Z_T");
  EXPECT_NEAR(j16.at("z_far_m").get<double>(), kZFar, 1e-6);

  // The text form prints the same figures.
  const Result t = ok({"design"});
  EXPECT_TRUE(contains(t.out, "14685.2")) << t.out;
  EXPECT_TRUE(contains(t.out, "Z_near = Z_far/2^(3/2)")) << t.out;
  EXPECT_TRUE(contains(t.out, "17611.2")) << t.out;
  EXPECT_TRUE(contains(t.out, "49812.0")) << t.out;
  EXPECT_TRUE(contains(t.out, "N = 128")) << t.out;
}

TEST_F(Cli, ScreenWritesFitsWithHeaderKeys) {
  const Result r = ok({"screen", "--n", "64", "--dx", "0.01", "--r0", "0.05", "--seed", "7", "--out", "s.fits"});
  EXPECT_TRUE(contains(r.out, "s.fits")) << r.out;
  const Image s = io::read_image(path("s.fits"), io::Shape::square);
  EXPECT_EQ(s.rows(), 64);
  EXPECT_DOUBLE_EQ(io::read_key_double(path("s.fits"), "DX"), 0.01);
  EXPECT_DOUBLE_EQ(io::read_key_double(path("s.fits"), "R0"), 0.05);
  EXPECT_EQ(io::read_key_long(path("s.fits"), "SEED"), 7);
  const double rms = std::sqrt((s - s.mean()).square().mean());
  EXPECT_GT(rms, 0.1) << "a screen at D/r0 ~ 13 has radians of phase";

  // Same seed, same bytes; another seed, another screen.
  ok({"screen", "--n", "64", "--dx", "0.01", "--r0", "0.05", "--seed", "7", "--out", "t.fits", "--json"});
  EXPECT_EQ(bytes("s.fits"), bytes("t.fits"));
  ok({"screen", "--n", "64", "--dx", "0.01", "--r0", "0.05", "--seed", "8", "--out", "u.fits"});
  EXPECT_FALSE((io::read_image(path("u.fits")) == s).all());
  EXPECT_EQ(tree(), (std::set<std::string>{"s.fits", "t.fits", "u.fits"}));
}

TEST_F(Cli, PropagateRoundTripReturnsTheField) {
  const int n = 64;
  const Field f = test_field(n);
  io::write_field(path("f.fits"), f);
  const Result r = ok({"propagate", "--in", "f.fits", "--z", "20", "--dx", "1e-3", "--out", "g.fits", "--json"});
  const json j = json::parse(r.out);
  EXPECT_NEAR(j.at("energy_out").get<double>(), j.at("energy_in").get<double>(), 1e-9 * j["energy_in"].get<double>());
  ok({"propagate", "--in", "g.fits", "--z", "-20", "--dx", "1e-3", "--out", "h.fits"});
  const Field g = io::read_field(path("g.fits"));
  const Field h = io::read_field(path("h.fits"));
  EXPECT_GT((g - f).abs().maxCoeff(), 0.1) << "propagation by 20 m should change the field";
  EXPECT_LE((h - f).abs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(io::read_key_double(path("g.fits"), "Z"), 20.0);
  EXPECT_DOUBLE_EQ(io::read_key_double(path("h.fits"), "DX"), 1e-3);
}

TEST_F(Cli, SimulateThenReconstructWritesTheReadmeFiles) {
  const Result s = ok({"simulate", "--oversample", "1", "--screens", "2", "--seed", "3", "--out", "sim", "--json"});
  const json sj = json::parse(s.out);
  EXPECT_EQ(sj.at("screens").get<int>(), 2);
  EXPECT_EQ(tree(), (std::set<std::string>{"sim", "sim/intensities_s000.fits", "sim/intensities_s001.fits",
                                           "sim/true_phase.fits"}));
  const auto planes = io::read_cube(path("sim/intensities_s001.fits"), io::Shape::square, 4);
  EXPECT_EQ(planes[0].rows(), 128);
  EXPECT_GT(planes[0].minCoeff(), -1e-9) << "intensities are photon counts";
  // 1e7 photons in the pupil, all planes together, less what falls outside the
  // 88 px detector crop at the far planes.
  const double photons = planes[0].sum() + planes[1].sum() + planes[2].sum() + planes[3].sum();
  EXPECT_LE(photons, 1e7 * (1 + 1e-9));
  EXPECT_GE(photons, 0.95e7);
  EXPECT_NEAR(io::read_key_double(path("sim/intensities_s000.fits"), "Z1"), kZFar, 1e-6);  // far planes first
  EXPECT_NEAR(io::read_key_double(path("sim/intensities_s000.fits"), "Z4"), -kZNear, 1e-6);
  EXPECT_EQ(io::read_key_long(path("sim/intensities_s001.fits"), "SEED"), 4);
  EXPECT_EQ(io::read_cube(path("sim/true_phase.fits"), io::Shape::square, 2).size(), 2u);

  const Result r = ok({"reconstruct", "--in", "sim", "--out", "rec", "--max-iter", "5", "--json"});
  const json m = json::parse(r.out);
  for (const char* key : {"rms_wfe_nm", "rms_wfe_wrapped_nm", "strehl", "iterations", "per_screen", "time_s"})
    EXPECT_TRUE(m.contains(key)) << "--json lacks " << key << ": " << r.out;
  ASSERT_EQ(m.at("per_screen").size(), 2u);
  const double it = m.at("iterations").get<double>();
  EXPECT_GE(it, 1.0);
  EXPECT_LE(it, 5.0);
  const double s0 = m["per_screen"][0].at("strehl").get<double>(), s1 = m["per_screen"][1].at("strehl").get<double>();
  EXPECT_NEAR(m.at("strehl").get<double>(), (s0 + s1) / 2, 1e-12) << "strehl is the mean over screens";
  EXPECT_GT(m.at("strehl").get<double>(), 0.0);
  EXPECT_LE(m.at("strehl").get<double>(), 1.0 + 1e-9);
  EXPECT_GT(m.at("rms_wfe_nm").get<double>(), 0.0);
  EXPECT_EQ(m["per_screen"][1].at("seed").get<int>(), 4);
  EXPECT_EQ(json::parse(bytes("rec/metrics.json")), m) << "metrics.json holds what --json printed";

  for (const char* f : {"reconstructed_phase.fits", "unwrapped_phase.fits", "residual_phase.fits"}) {
    const auto cube = io::read_cube(path(std::string("rec/") + f), io::Shape::square, 2);
    EXPECT_EQ(cube[0].rows(), 128) << f;
  }
  for (const char* f : {"intensities.png", "phases.png", "convergence.png"})
    EXPECT_TRUE(is_png(bytes(std::string("rec/") + f))) << f << " is not a PNG";
  std::set<std::string> want{"sim", "sim/intensities_s000.fits", "sim/intensities_s001.fits", "sim/true_phase.fits",
                             "rec"};
  for (const char* f : {"reconstructed_phase.fits", "unwrapped_phase.fits", "residual_phase.fits", "metrics.json",
                        "intensities.png", "phases.png", "convergence.png"})
    want.insert(std::string("rec/") + f);
  EXPECT_EQ(tree(), want);
}

TEST_F(Cli, ReconstructWithoutTruthWritesThePhase) {
  ok({"simulate", "--oversample", "1", "--out", "sim"});
  fs::remove(path("sim/true_phase.fits"));
  const Result r = ok({"reconstruct", "--in", "sim", "--out", "rec", "--max-iter", "3", "--json"});
  const json m = json::parse(r.out);
  EXPECT_FALSE(m.contains("rms_wfe_nm")) << "no truth, no residual";
  EXPECT_EQ(m.at("iterations").get<double>(), 3.0);
  EXPECT_EQ(io::read_cube(path("rec/reconstructed_phase.fits")).size(), 1u);
  EXPECT_FALSE(fs::exists(path("rec/residual_phase.fits")));
  EXPECT_TRUE(is_png(bytes("rec/phases.png")));
}

TEST_F(Cli, FixedEngineWritesTheSameFiles) {
  ok({"simulate", "--oversample", "1", "--out", "sim"});
  expect_bad({"reconstruct", "--in", "sim", "--data-bits", "18", "--out", "rec"}, "--data-bits");
  expect_bad({"reconstruct", "--in", "sim", "--engine", "fixed", "--data-bits", "5", "--out", "rec"}, "data 5");
  const Result r = ok({"reconstruct", "--in", "sim", "--engine", "fixed", "--max-iter", "5", "--out", "rec", "--json"});
  const json m = json::parse(r.out);
  EXPECT_EQ(m.at("engine").get<std::string>(), "fixed");
  for (const char* key : {"rms_wfe_nm", "rms_wfe_wrapped_nm", "strehl", "iterations", "per_screen", "time_s"})
    EXPECT_TRUE(m.contains(key)) << "--json lacks " << key << ": " << r.out;
  for (const char* f : {"reconstructed_phase.fits", "unwrapped_phase.fits", "residual_phase.fits", "metrics.json",
                        "intensities.png", "phases.png", "convergence.png"})
    EXPECT_TRUE(fs::is_regular_file(path(std::string("rec/") + f))) << f;
}

TEST_F(Cli, ConfigJsonAndTomlEqualTheFlagsAndFlagsWin) {
  const std::vector<std::string> flags{"--oversample", "1",  "--dr0",    "6",
                                       "--seed",       "11", "--planes", "-20000,20000,-45000,45000"};
  ok(cat({"simulate", "--out", "flags"}, flags));
  std::ofstream(path("c.json")) << R"({
    // comments are allowed
    "oversample": 1, "dr0": 6, "seed": 11, "planes": [-20000, 20000, -45000, 45000]
  })";
  ok({"simulate", "--config", "c.json", "--out", "from_json"});
  std::ofstream(path("c.toml")) << "oversample = 1\ndr0 = 6.0\nseed = 11\nplanes = [-20000, 20000, -45000, 45000]\n";
  ok({"simulate", "--config", "c.toml", "--out", "from_toml"});
  // The config says seed 99 and D/r0 = 4; the command line wins.
  std::ofstream(path("other.toml")) << "oversample = 1\ndr0 = 4\nseed = 99\nplanes = \"-20000,20000,-45000,45000\"\n";
  ok({"simulate", "--config", "other.toml", "--seed", "11", "--dr0", "6", "--out", "flags_win"});
  ok({"simulate", "--config=other.toml", "--out", "config_only"});
  for (const char* f : {"intensities_s000.fits", "true_phase.fits"}) {
    const std::string want = bytes(std::string("flags/") + f);
    ASSERT_FALSE(want.empty());
    EXPECT_EQ(bytes(std::string("from_json/") + f), want) << f;
    EXPECT_EQ(bytes(std::string("from_toml/") + f), want) << f;
    EXPECT_EQ(bytes(std::string("flags_win/") + f), want) << f;
    EXPECT_NE(bytes(std::string("config_only/") + f), want) << f << ": the config's seed 99 was not used";
  }
  EXPECT_EQ(io::read_key_long(path("config_only/intensities_s000.fits"), "SEED"), 99);
  EXPECT_NEAR(io::read_key_double(path("from_toml/intensities_s000.fits"), "Z3"), -45000.0, 1e-9);

  // Booleans: "poisson": true adds noise like --poisson; --json in a config prints JSON.
  std::ofstream(path("r.json")) << R"({"oversample": 1, "max-iter": 2, "json": true, "poisson": true})";
  const Result r = ok({"reconstruct", "--config", "r.json", "--out", "rec"});
  EXPECT_EQ(json::parse(r.out).at("iterations").get<double>(), 2.0);
  const Result f = ok({"reconstruct", "--oversample", "1", "--max-iter", "2", "--json", "--poisson", "--out", "rec2"});
  EXPECT_EQ(bytes("rec/reconstructed_phase.fits"), bytes("rec2/reconstructed_phase.fits"));
  ok({"reconstruct", "--config", "r.json", "--max-iter", "3", "--out", "rec3"});
  EXPECT_EQ(json::parse(bytes("rec3/metrics.json")).at("iterations").get<double>(), 3.0);
}

TEST_F(Cli, SameSeedSameBits) {
  const std::vector<std::string> a{"reconstruct", "--oversample", "2", "--max-iter", "3", "--seed", "5"};
  ok(cat(a, {"--out", "one"}));
  ok(cat(a, {"--out", "two"}));
  ok({"reconstruct", "--oversample", "2", "--max-iter", "3", "--seed", "6", "--out", "three"});
  for (const char* f : {"reconstructed_phase.fits", "unwrapped_phase.fits", "residual_phase.fits"}) {
    const std::string one = bytes(std::string("one/") + f);
    ASSERT_FALSE(one.empty()) << f;
    EXPECT_EQ(bytes(std::string("two/") + f), one) << f;
    EXPECT_NE(bytes(std::string("three/") + f), one) << f << ": another seed gave the same bits";
  }
  // The same with photon and read noise (seeded too).
  const std::vector<std::string> noisy{"simulate", "--oversample", "1", "--poisson", "--read-noise", "2"};
  ok(cat(noisy, {"--out", "n1"}));
  ok(cat(noisy, {"--out", "n2"}));
  EXPECT_EQ(bytes("n1/intensities_s000.fits"), bytes("n2/intensities_s000.fits"));
}

TEST_F(Cli, FftwMatchesKissAndKeepsWisdom) {
  const Result probe = run({"simulate", "--oversample", "1", "--fft", "fftw", "--out", "fftw"},
                           {"NLCWFS_FFTW_WISDOM=" + (dir_ / "wisdom").string()});
  if (probe.rc == 2 && contains(probe.err, "no FFTW")) GTEST_SKIP() << "built without FFTW";
  ASSERT_EQ(probe.rc, 0) << probe.err;
  EXPECT_TRUE(fs::exists(dir_ / "wisdom")) << "the measured plans are kept in NLCWFS_FFTW_WISDOM";
  ok({"simulate", "--oversample", "1", "--fft", "kiss", "--out", "kiss"});
  const auto a = io::read_cube(path("fftw/intensities_s000.fits"));
  const auto b = io::read_cube(path("kiss/intensities_s000.fits"));
  ASSERT_EQ(a.size(), b.size());
  for (size_t p = 0; p < a.size(); ++p)
    EXPECT_LE((a[p] - b[p]).abs().maxCoeff(), 1e-9 * b[p].abs().maxCoeff()) << "plane " << p;
}

TEST_F(Cli, RunPrintsTheTableAndWritesTheResultsFolder) {
  const Result r = ok({"run", "--oversample", "2", "--max-iter", "5", "--out", "results"});
  for (const char* row : {"residual WFE (nm RMS)", "Strehl", "iterations", "GS time"})
    EXPECT_TRUE(contains(r.out, row)) << "table lacks '" << row << "':\n" << r.out;
  EXPECT_TRUE(contains(r.out, "results")) << r.out;
  EXPECT_TRUE(r.err.empty()) << "no progress line or warning when stderr is a file: " << r.err;
  for (const char* f : {"intensities_s000.fits", "true_phase.fits", "reconstructed_phase.fits", "unwrapped_phase.fits",
                        "residual_phase.fits", "metrics.json", "intensities.png", "phases.png", "convergence.png"})
    EXPECT_TRUE(fs::is_regular_file(path(std::string("results/") + f))) << f;
  const json m = json::parse(bytes("results/metrics.json"));
  EXPECT_EQ(m.at("n").get<int>(), 128);
  EXPECT_LE(m.at("iterations").get<double>(), 5.0);
  // Into an existing folder: its other files stay.
  std::ofstream(path("results/notes.txt")) << "keep\n";
  ok({"run", "--oversample", "1", "--max-iter", "2", "--out", "results/"});
  EXPECT_EQ(bytes("results/notes.txt"), "keep\n");
  EXPECT_EQ(json::parse(bytes("results/metrics.json")).at("iterations").get<double>(), 2.0);
  tree();  // no *.partial-* leftovers
}

}  // namespace
