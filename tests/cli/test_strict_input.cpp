// Issue 10, items 2-4, 7 and 8 and its message list: bad input of every kind
// (flags, config keys, screen-file headers, FITS sizes) exits 2 naming the
// input it came from and what is allowed, leaving nothing behind
// (docs/usage.md, "Numbers", "Limits", "Memory").
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

class StrictInput : public CliFixture {
 protected:
  StrictInput() : CliFixture("nlcwfs_test_strict") {}
  // A two-screen simulation folder "sim" at N = 128.
  void simulate_two() { ok({"simulate", "--oversample", "1", "--screens", "2", "--out", "sim"}); }
  // A (2, 16, 16) field cube, every sample `value`.
  static void write_field_fits(const std::string& file, double value) {
    fitsfile* f = nullptr;
    int status = 0;
    fits_create_file(&f, file.c_str(), &status);
    long axes[3] = {16, 16, 2};
    fits_create_img(f, DOUBLE_IMG, 3, axes, &status);
    std::vector<double> z(16 * 16 * 2, value);
    fits_write_img(f, TDOUBLE, 1, long(z.size()), z.data(), &status);
    fits_close_file(f, &status);
    ASSERT_EQ(status, 0);
  }
  void reconstruct_bad(const std::string& folder, const std::vector<std::string>& parts) {
    expect_bad({"reconstruct", "--in", folder, "--max-iter", "2", "--out", "rec"}, parts);
  }
};

// Item 2: every screen's header must agree with the setup.
TEST_F(StrictInput, EveryScreenHeaderIsCheckedAgainstTheFirst) {
  simulate_two();
  for (const char* key : {"Z3", "DX", "WAVELEN", "DIAM", "PHOTONS"}) {
    const std::string folder = std::string("edit_") + key;
    fs::copy(path("sim"), path(folder));
    const std::string f = path(folder + "/intensities_s001.fits");
    set_fits_key(f, key, 1.25);
    reconstruct_bad(folder, {"intensities_s001.fits", std::string("'") + key + "'", "intensities_s000.fits"});
  }
  fs::copy(path("sim"), path("edit_detpx"));
  set_fits_key(path("edit_detpx/intensities_s001.fits"), "DETPX", 64L);
  reconstruct_bad("edit_detpx", {"intensities_s001.fits", "'DETPX'"});
}

// Item 3: a header value is checked as the same value given as a flag.
TEST_F(StrictInput, HeaderPlanesAreCheckedAsPlanesFlags) {
  simulate_two();
  fs::copy(path("sim"), path("far"));
  set_fits_key(path("far/intensities_s000.fits"), "Z2", 1e308);
  reconstruct_bad("far", {"intensities_s000.fits", "'Z2'", "allowed"});
  fs::copy(path("sim"), path("zero"));
  set_fits_key(path("zero/intensities_s000.fits"), "Z1", 0.0);
  reconstruct_bad("zero", {"'Z1'", "z != 0"});
  // A far plane the grid aliases: warned about, as --planes with --n is.
  fs::copy(path("sim"), path("alias"));
  for (const char* f : {"alias/intensities_s000.fits", "alias/intensities_s001.fits"})
    set_fits_key(path(f), "Z4", 5e6);
  const Result r = ok({"reconstruct", "--in", "alias", "--max-iter", "1", "--out", "rec"});
  EXPECT_TRUE(contains(r.err, "warning: '")) << r.err;
  EXPECT_TRUE(contains(r.err, "aliasing")) << r.err;
}

// With --in the setup is the folder's: a flag that would set it is refused
// by name, not ignored (from the command line and from a config alike).
TEST_F(StrictInput, SetupFlagsWithInAreRefused) {
  simulate_two();
  expect_bad({"reconstruct", "--in", "sim", "--planes=-1e3,1e3", "--out", "rec"}, {"--planes", "folder's headers"});
  expect_bad({"reconstruct", "--in", "sim", "--dr0", "4", "--out", "rec"}, {"--dr0", "allowed with --in"});
  expect_bad({"reconstruct", "--in", "sim", "--screens", "1", "--out", "rec"}, {"--screens"});
  {
    std::ofstream cfg(path("setup.json"));
    cfg << R"({"seed": 7})";
  }
  expect_bad({"reconstruct", "--config", "setup.json", "--in", "sim", "--out", "rec"}, {"seed", "setup.json"});
  ok({"reconstruct", "--in", "sim", "--max-iter", "1", "--tol", "1e-9", "--out", "rec"});
}

// Item 3: garbage derived values are refused, named by the flag they came from.
TEST_F(StrictInput, DerivedValuesAreNamedByTheirFlag) {
  expect_bad({"run", "--oversample", "1", "--max-iter", "2", "--photons", "1e155", "--out", "r"},
             {"--photons = 1e155", "allowed"});
  for (const char* flag : {"--diameter", "--wavelength", "--dr0", "--px-per-r0"})
    expect_bad({"design", flag, "1e308"}, {std::string(flag) + " = 1e308", "allowed"});
  expect_bad({"reconstruct", "--in", "", "--out", "r"}, {"--in is empty"});
  expect_bad({"reconstruct", "--in=", "--out", "r"}, {"--in is empty"});
  write_field_fits(path("f.fits"), 1.0);
  expect_bad({"propagate", "--in", "f.fits", "--z", "1e308", "--dx", "1e-3", "--out", "g.fits"},
             {"--z", "allowed: |z| <="});
}

// Item 4: decimal only, range-checked, on the command line and in configs alike.
TEST_F(StrictInput, NumbersAreDecimalAndRangeChecked) {
  ok({"screen", "--n=0256", "--seed", "7", "--out", "a.fits"});
  ok({"screen", "--n=256", "--seed", "7", "--out", "b.fits"});
  EXPECT_EQ(bytes("a.fits"), bytes("b.fits")) << "0256 must read as 256, not octal";
  expect_bad({"simulate", "--dr0=0x8", "--out", "o"}, {"--dr0 = '0x8'", "decimal"});
  expect_bad({"simulate", "--seed", "-1", "--out", "o"}, {"--seed = -1", "allowed"});
  expect_bad({"simulate", "--seed", "99999999999999999999999999", "--out", "o"}, {"--seed", "allowed"});
  expect_bad({"screen", "--seed", "-1", "--out", "s.fits"}, {"--seed = -1"});
  expect_bad({"simulate", "--detector", "-2", "--out", "o"}, {"--detector = -2", "allowed"});
  expect_bad({"simulate", "--n", "8.0", "--out", "o"}, {"--n = 8.0"});
  const std::vector<std::pair<std::string, std::string>> configs{
      {R"({"dr0": false})", "is false"}, {R"({"dr0": [8]})", "is a list"}, {R"({"dr0": true})", "is true"},
      {R"({"dr0": "0x8"})", "'0x8'"},    {R"({"n": 8.5})", "an integer"}, {R"({"dr0": 1e999})", "range of a double"}};
  for (const auto& [text, part] : configs) {
    std::ofstream(path("c.json")) << text;
    // --out after --config: a swallowed argument would show as a missing or stray value.
    expect_bad({"simulate", "--config", "c.json", "--out", "o"}, {"c.json", part});
  }
}

// Item 7: memory is estimated before allocating; FITS sizes are checked.
TEST_F(StrictInput, MemoryIsBoundedBeforeAllocating) {
  expect_bad({"simulate", "--px-per-r0", "36", "--oversample", "1", "--out", "o"}, {"--px-per-r0 = 36", "n <= 8192"});
  expect_bad({"screen", "--n", "100000", "--out", "s.fits"}, {"--n = 100000", "allowed"});
  expect_bad({"screen", "--n", "16384", "--max-memory", "1G", "--out", "s.fits"},
             {"needs about", "--max-memory = 1.0 GB"});
  expect_bad({"simulate", "--oversample", "4", "--max-memory", "40M", "--out", "o"}, {"needs about", "--max-memory"});
  expect_bad({"simulate", "--max-memory", "lots", "--out", "o"}, {"--max-memory", "allowed"});
  // A 69 KB file whose header claims (2, 16384, 16384) doubles: refused before reading.
  {
    auto card = [](const std::string& key, const std::string& value) {
      std::string c = key;
      c.resize(8, ' ');
      c += "= " + std::string(20 - value.size(), ' ') + value;
      c.resize(80, ' ');
      return c;
    };
    std::string header = card("SIMPLE", "T") + card("BITPIX", "-64") + card("NAXIS", "3") +
                         card("NAXIS1", "16384") + card("NAXIS2", "16384") + card("NAXIS3", "2");
    header += std::string("END").append(77, ' ');
    header.resize(2880, ' ');
    std::ofstream(path("big.fits"), std::ios::binary) << header << std::string(24 * 2880, '\0');
    ASSERT_LT(fs::file_size(path("big.fits")), 100000u);
  }
  expect_bad({"propagate", "--in", "big.fits", "--z", "1", "--dx", "1e-3", "--out", "g.fits"},
             {"big.fits", "header promises"});
}

// Item 7: screens stream to disk: the peak memory of simulate and reconstruct
// does not grow with --screens (held together, 60 screens of 4 planes at
// N = 256 would add 150 MB).
TEST_F(StrictInput, MemoryDoesNotGrowWithScreens) {
  std::map<std::string, long> peak;
  for (const char* screens : {"2", "60"}) {
    int rc = -1;
    const std::string sim = std::string("sim") + screens;
    peak[std::string("simulate ") + screens] = wait_for_peak_kb(
        start({"simulate", "--n", "256", "--oversample", "1", "--screens", screens, "--out", sim}, "sim"), &rc);
    ASSERT_EQ(rc, 0);
    peak[std::string("reconstruct ") + screens] =
        wait_for_peak_kb(start({"reconstruct", "--in", sim, "--max-iter", "1", "--out", "rec"}, "rec"), &rc);
    ASSERT_EQ(rc, 0);
  }
  for (const char* cmd : {"simulate ", "reconstruct "}) {
    const long few = peak[std::string(cmd) + "2"], many = peak[std::string(cmd) + "60"];
    EXPECT_LT(many, few + 20 * 1024) << cmd << "peak " << few << " KB at 2 screens, " << many << " KB at 60";
  }
}

// Item 7: memory that runs out anyway (the estimate passed, the system had
// less) exits 1 saying so, not "std::bad_alloc", and leaves nothing.
TEST_F(StrictInput, OutOfMemoryExitsOneSayingSo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"screen", "--n", "8192", "--max-memory", "1T", "--out", "s.fits"},
        std::vector<std::string>{"simulate", "--n", "2048", "--oversample", "4", "--max-memory", "1T", "--out", "o"}}) {
    SCOPED_TRACE(join_args(args));
    const Result r = run_with_address_limit(args, rlim_t(400) << 20);
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "out of memory")) << r.err;
    EXPECT_FALSE(contains(r.err, "std::bad_alloc")) << r.err;
    EXPECT_TRUE(tree().empty()) << "left behind: " << *tree().begin();
  }
}

// Item 8: one plane-count limit for simulate and reconstruct.
TEST_F(StrictInput, OnePlaneCountLimit) {
  std::string planes65, planes64;
  for (int k = 1; k <= 65; ++k) (k == 1 ? planes65 : planes65 += ",") += std::to_string(k * 10);
  planes64 = planes65.substr(0, planes65.rfind(','));
  expect_bad({"simulate", "--n", "128", "--planes", planes65, "--out", "o"}, {"--planes", "allowed: 1 to 64"});
  ok({"simulate", "--oversample", "1", "--n", "128", "--planes", planes64, "--out", "sim64"});
  ok({"reconstruct", "--in", "sim64", "--max-iter", "1", "--out", "rec64"});
}

// The message list of issue 10.
TEST_F(StrictInput, MessagesNameTheInput) {
  fs::create_directory(path("dir"));
  expect_bad({"screen", "--n", "64", "--out", "dir"}, {"--out 'dir' is a folder"});
  expect_bad({"study", "sampling", "--sampling=", "--out", "o"}, {"--sampling is empty"});
  // An output that cannot be written is a failure while running, the same for files and folders.
  std::ofstream(path("plain")) << "x";
  expect_bad({"screen", "--n", "64", "--out", "plain/s.fits"}, {"--out 'plain/s.fits'", "Not a directory"}, 1);
  expect_bad({"simulate", "--oversample", "1", "--out", "plain/o"}, {"--out 'plain/o'", "Not a directory"}, 1);
  expect_bad({"propagate", "--in", "dir", "--z", "1", "--dx", "1e-3", "--out", "g.fits"}, {"'dir'", "folder"});
  // A zero field: refused naming the file, not "energy ratio -nan".
  write_field_fits(path("zero.fits"), 0.0);
  expect_bad({"propagate", "--in", "zero.fits", "--z", "1", "--dx", "1e-3", "--out", "g.fits"},
             {"zero.fits", "zero everywhere"});
}

}  // namespace
