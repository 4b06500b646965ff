// Issue 10, "Done when": a fuzz-style sweep of bad input. Generated from
// fixed tables (so the run is deterministic): every numeric flag of the
// commands given values that no flag allows, on the command line and as
// config keys, and simulation folders whose screen headers or FITS bytes are
// spoiled. Each must exit 2, name the input (flag, key or file) on stderr,
// and leave the work folder as it was (docs/usage.md, "Exit status").
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using namespace nlcwfs::cli_test;

namespace {

class FuzzBadInput : public CliFixture {
 protected:
  FuzzBadInput() : CliFixture("nlcwfs_test_fuzz") {}
  int cases_ = 0;
  void bad(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
    ++cases_;
    expect_bad(args, parts);
  }
};

// Values no numeric flag takes: not decimal, not finite, out of any double.
const std::vector<std::string> kNotNumbers{"0x8", "1e999", "nan",  "inf",  "abc", "1e",  "8x",
                                           "--5", "1..2",  "9e9999", " 8", "0b101", "1_000", "-1e999"};

struct FlagSet {
  std::vector<std::string> command;  // the subcommand and the flags it needs
  std::vector<std::string> flags;
};

const std::vector<FlagSet> kCommands{
    {{"simulate", "--out", "o"},
     {"--diameter", "--wavelength", "--dr0", "--px-per-r0", "--n", "--detector", "--oversample", "--screens", "--seed",
      "--photons", "--read-noise", "--tol", "--max-iter", "--L0", "--l0", "--planes"}},
    {{"screen", "--out", "s.fits"}, {"--n", "--dx", "--r0", "--L0", "--l0", "--subharmonics", "--seed"}},
    {{"design"}, {"--diameter", "--wavelength", "--dr0", "--px-per-r0", "--to-diameters"}},
    {{"study", "sampling", "--out", "o"}, {"--sampling", "--trials"}},
};

TEST_F(FuzzBadInput, BadFlagValuesAndConfigKeys) {
  unsigned lcg = 12345;  // picks "--flag=value" or "--flag value" per case
  for (const FlagSet& c : kCommands)
    for (const std::string& flag : c.flags)
      for (const std::string& v : kNotNumbers) {
        // Lists take "1, 2": a space after a comma (or before the first item) is allowed there.
        if (v == " 8" && (flag == "--planes" || flag == "--to-diameters" || flag == "--sampling")) continue;
        lcg = lcg * 1103515245u + 12345u;
        std::vector<std::string> args = c.command;
        if ((lcg >> 16) & 1 || v[0] == '-') {
          args.push_back(flag + "=" + v);
        } else {
          args.push_back(flag);
          args.push_back(v);
        }
        bad(args, {flag});
      }
  // The same keys in a config file, with values of every wrong kind.
  const std::vector<std::string> wrong_kinds{"true", "false", "null", "{}", "[[1]]", "\"0x8\"", "1e999", "\"\""};
  for (const std::string& key : kCommands[0].flags)
    for (const std::string& v : wrong_kinds) {
      std::ofstream(path("c.json")) << "{\"" << key.substr(2) << "\": " << v << "}";
      bad({"simulate", "--config", "c.json", "--out", "o"}, {"c.json"});
      EXPECT_TRUE(contains(slurp(dir_ / "stderr"), key.substr(2)) || contains(slurp(dir_ / "stderr"), "1e999"))
          << key << " = " << v << ": " << slurp(dir_ / "stderr");
    }
  EXPECT_GE(cases_, 200);
  std::printf("%d bad argument lists\n", cases_);
}

TEST_F(FuzzBadInput, SpoiledSimulationFolders) {
  ok({"simulate", "--oversample", "1", "--screens", "2", "--out", "sim"});
  const std::vector<std::string> keys{"DX", "WAVELEN", "DIAM", "PHOTONS", "DETPX", "NPLANES", "Z1", "Z2", "Z3", "Z4",
                                      "SEED"};
  const std::vector<double> values{-1.0, 0.0, 1e308, 1e-310, 3.5, 1e30};
  int k = 0;
  for (const std::string& key : keys)
    for (double v : values) {
      const bool integer_key = key == "DETPX" || key == "NPLANES" || key == "SEED";
      if (integer_key && v != std::floor(v)) continue;
      if (key == "SEED" && v == 0.0) continue;  // a valid seed: each screen has its own
      const std::string folder = "f" + std::to_string(k++);
      fs::copy(path("sim"), path(folder));
      const std::string file = folder + "/intensities_s00" + std::to_string(k % 2) + ".fits";
      if (integer_key && std::fabs(v) < 1e18)
        set_fits_key(path(file), key, long(v));
      else
        set_fits_key(path(file), key, v);
      // Named by the file and a header key: the key changed, or the one a derived check trips on
      // (WAVELEN = 1e308 passes as a length and leaves no plane in reach: 'Z1' is named).
      bad({"reconstruct", "--in", folder, "--max-iter", "1", "--out", "rec"}, {"intensities_s00", "header"});
      fs::remove_all(path(folder));
    }
  // Truncated files: cut inside the header and inside the data (not only in
  // the padding of the last 2880-byte block, which holds no data).
  const std::string whole = bytes("sim/intensities_s001.fits");
  for (std::size_t cut : {std::size_t(0), std::size_t(100), std::size_t(2880), std::size_t(5000), whole.size() / 2,
                          whole.size() - 3000}) {
    const std::string folder = "t" + std::to_string(cut);
    fs::copy(path("sim"), path(folder));
    std::ofstream(path(folder + "/intensities_s001.fits"), std::ios::binary | std::ios::trunc) << whole.substr(0, cut);
    bad({"reconstruct", "--in", folder, "--max-iter", "1", "--out", "rec"}, {"intensities_s001.fits"});
    fs::remove_all(path(folder));
  }
  EXPECT_GE(cases_, 50);
  std::printf("%d spoiled folders\n", cases_);
}

}  // namespace
