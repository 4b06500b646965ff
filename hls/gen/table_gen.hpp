// The ONE generator of every constant table of the fixed-point kernel
// (docs/architecture.md, "Contracts between the layers"): twiddles, the 1-D transfer factor of every
// plane-to-plane step in bit-reversed order, the pupil mask, the CORDIC
// angles and gain, and the configuration words (detector window,
// convergence threshold, 1/n_pupil), all from one SensorSetup and one set of
// widths.
//
// Who calls it:
//   - the program nlcwfs_gen_tables (hls/gen/nlcwfs_gen_tables.cpp), run by
//     CMake at build time for the default configurations: it writes C++ data
//     (build/hls/generated/*.hpp) and $readmemh files (*.mem) for rtl/;
//   - the host entry (hls/host.cpp) at run time, for whatever setup the user
//     asks for (a build cannot know every setup). The same functions, so a
//     table compiled in and a table made at run time are the same words
//     (tests/hls/test_hls_tables.cpp checks it).
// No table is written by hand anywhere.
//
// Word formats (raw two's-complement integers, as the kernel and RTL hold them):
//   twiddle   W_N^k = exp(-2 pi i k / N), k = 0..N/2-1, fixed<Wc, 2>:
//             raw = round_half_even(v 2^(Wc-2)) (1.0 = 2^(Wc-2), exact)
//   transfer  step k (z_k - z_{k-1}, z_0 = 0; the last step returns to z = 0)
//             H(bitrev(i)) from model/propagator.hpp transfer_1d, fixed<Wc, 2>
//   pupil     N x N bits, row-major: model/pupil.hpp circular_mask
//   cordic    angle of step i in turns, angle_bits + angle_guard fraction
//             bits (fixedpoint/cordic_table.hpp cordic_angle_raw), and 1/K_n
//             with gain_bits fraction bits
//   tol_sq_n  ceil((tol / lambda 2^angle_bits)^2 n_pupil): converged when the
//             sum over the pupil of (angle change in LSB)^2 is below it
//             (RMS change < tol, as model/gs.cpp)
//   inv_npupil round(2^40 / n_pupil)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hls/params.hpp"
#include "model/gs.hpp"
#include "model/sensor.hpp"

namespace nlcwfs::hls {

struct TableSpec {
  SensorSetup setup;
  int coef_bits = 18;
  int cordic_iters = 16;
  int angle_bits = 16;
  int angle_guard = 4;
  int gain_bits = 18;
  double tol_m = GsConfig::kDefaultTol;  // the model's default, so a default table stops where model/gs.cpp does
  int max_iter = 20;

  void validate() const;  // throws std::invalid_argument naming the bad value
};

struct TableWords {
  int n = 0;
  int coef_bits = 0;
  std::vector<std::int64_t> twiddle_re, twiddle_im;                 // N/2
  std::vector<std::vector<std::int64_t>> transfer_re, transfer_im;  // P+1 steps x N, bit-reversed
  std::vector<std::uint8_t> pupil;                                  // N*N, row-major
  std::vector<std::int64_t> cordic_angles;                          // cordic_iters words
  int cordic_angle_frac = 0;
  std::int64_t cordic_inv_gain = 0;
  std::int64_t cordic_inv_gain2 = 0;  // 1/K^2, 18 fraction bits (hls/relax.hpp)
  int gain_bits = 0;
  KernelConfig config;
};

// Index with its log2(n) bits reversed.
int bit_reverse(int i, int log2n);

// Round v * 2^frac to the nearest integer, ties to even, and clamp to a
// signed `bits`-bit word.
std::int64_t quantise_word(double v, int frac, int bits);

TableWords generate_tables(const TableSpec& spec);

// The twiddle words alone (re, im), for FFT-only uses (tests, benchmarks).
void twiddle_words(int n, int coef_bits, std::vector<std::int64_t>& re, std::vector<std::int64_t>& im);

// Files: <dir>/<name>_twiddle.mem, _transfer.mem, _pupil.mem, _cordic.mem,
// _config.mem (one hex word per line, two's complement in the word width;
// complex words as {im, re} concatenated, im in the upper half).
std::vector<std::string> write_mem_files(const TableWords& t, const std::string& dir, const std::string& name);

// <dir>/n<N>_c<coef_bits>_twiddle.mem: the twiddle table alone, for an RTL
// build at any N (rtl/synth.sh); the same words and format as _twiddle.mem.
std::string write_twiddle_mem(int n, int coef_bits, const std::string& dir);

// A C++ header with the words as constexpr arrays in namespace
// nlcwfs::hls::generated::<name>.
void write_cpp_tables(const TableWords& t, const std::string& path, const std::string& name);

}  // namespace nlcwfs::hls
