// The table generator; see table_gen.hpp for the formats.
//
// Twiddles are computed in long double (64-bit significand) and rounded once
// to the word: with at most 27 bits a rounding decision could only go the
// other way for a value within ~2^-37 LSB of a tie, and cos/sin of these
// arguments are never that close (checked: the C model and the .mem files
// are written from the same words anyway, so the bits agree by construction).
#include "hls/gen/table_gen.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "fixedpoint/constexpr_math.hpp"
#include "fixedpoint/cordic_table.hpp"
#include "model/propagator.hpp"
#include "model/pupil.hpp"

namespace nlcwfs::hls {

void TableSpec::validate() const {
  setup.validate();
  const int n = setup.grid.n;
  if (!is_pow2(n) || n < 32 || n > 512)
    throw std::invalid_argument("hls tables: grid n = " + std::to_string(n) +
                                ": the kernel supports powers of two 32..512");
  if (coef_bits < 8 || coef_bits > 27)
    throw std::invalid_argument("hls tables: coef_bits = " + std::to_string(coef_bits) + ": allowed 8..27");
  if (cordic_iters < 4 || cordic_iters > 30)
    throw std::invalid_argument("hls tables: cordic_iters = " + std::to_string(cordic_iters) + ": allowed 4..30");
  if (angle_bits < 8 || angle_bits + angle_guard > 60 || angle_guard < 0)
    throw std::invalid_argument("hls tables: angle_bits = " + std::to_string(angle_bits) + ", angle_guard = " +
                                std::to_string(angle_guard) + ": allowed angle_bits >= 8, sum <= 60");
  if (gain_bits < 8 || gain_bits > 40)
    throw std::invalid_argument("hls tables: gain_bits = " + std::to_string(gain_bits) + ": allowed 8..40");
  if (!(tol_m >= 0.0) || !std::isfinite(tol_m)) {
    std::ostringstream s;
    s << "hls tables: tol = " << tol_m << " m: must be a finite number >= 0";
    throw std::invalid_argument(s.str());
  }
}

int bit_reverse(int i, int log2n) {
  int r = 0;
  for (int b = 0; b < log2n; ++b) r |= ((i >> b) & 1) << (log2n - 1 - b);
  return r;
}

std::int64_t quantise_word(double v, int frac, int bits) {
  const double scaled = std::ldexp(v, frac);
  const double r = std::nearbyint(scaled);  // default rounding mode: ties to even
  const double hi = std::ldexp(1.0, bits - 1) - 1.0, lo = -std::ldexp(1.0, bits - 1);
  return static_cast<std::int64_t>(r > hi ? hi : (r < lo ? lo : r));
}

void twiddle_words(int n, int coef_bits, std::vector<std::int64_t>& re, std::vector<std::int64_t>& im) {
  if (!is_pow2(n) || n < 2 || coef_bits < 3 || coef_bits > 62)
    throw std::invalid_argument("twiddle_words: n = " + std::to_string(n) + ", coef_bits = " +
                                std::to_string(coef_bits) + ": need a power of two n >= 2 and 3..62 bits");
  const long double pi = fx::cmath::pi();
  re.clear();
  im.clear();
  for (int k = 0; k < n / 2; ++k) {
    const long double a = -2 * pi * k / n;
    // Rounded from long double directly (no double in between).
    const long double sc = std::ldexp(1.0L, coef_bits - 2);
    re.push_back(static_cast<std::int64_t>(std::nearbyint(std::cos(a) * sc)));
    im.push_back(static_cast<std::int64_t>(std::nearbyint(std::sin(a) * sc)));
  }
}

TableWords generate_tables(const TableSpec& spec) {
  spec.validate();
  const SensorSetup& s = spec.setup;
  const int n = s.grid.n, log2n = log2_exact(n), frac = spec.coef_bits - 2;
  TableWords t;
  t.n = n;
  t.coef_bits = spec.coef_bits;

  twiddle_words(n, spec.coef_bits, t.twiddle_re, t.twiddle_im);

  double z_prev = 0.0;
  std::vector<double> steps;
  for (double z : s.planes) {
    steps.push_back(z - z_prev);
    z_prev = z;
  }
  steps.push_back(0.0 - z_prev);
  for (double dz : steps) {
    const Eigen::ArrayXcd h = transfer_1d(s.grid, dz);
    std::vector<std::int64_t> re(n), im(n);
    for (int i = 0; i < n; ++i) {
      const cplx v = h(bit_reverse(i, log2n));
      re[i] = quantise_word(v.real(), frac, spec.coef_bits);
      im[i] = quantise_word(v.imag(), frac, spec.coef_bits);
    }
    t.transfer_re.push_back(re);
    t.transfer_im.push_back(im);
  }

  const Mask pupil = circular_mask(s.grid, s.diameter);
  t.pupil.resize(std::size_t(n) * n);
  for (int i = 0; i < n * n; ++i) t.pupil[i] = pupil(i) ? 1 : 0;

  t.cordic_angle_frac = spec.angle_bits + spec.angle_guard;
  for (int i = 0; i < spec.cordic_iters; ++i) t.cordic_angles.push_back(fx::cordic_angle_raw(i, t.cordic_angle_frac));
  t.gain_bits = spec.gain_bits;
  t.cordic_inv_gain = fx::cordic_inv_gain_raw(spec.cordic_iters, spec.gain_bits);
  t.cordic_inv_gain2 = fx::cordic_inv_gain2_raw(spec.cordic_iters, kInvGain2Frac);

  KernelConfig& c = t.config;
  c.planes = static_cast<int>(s.planes.size());
  c.max_iter = spec.max_iter;
  c.crop_lo = n / 2 - s.crop() / 2;
  c.crop_hi = c.crop_lo + s.crop();
  c.n_pupil = static_cast<int>(count(pupil));
  c.inv_npupil = static_cast<std::uint64_t>(std::llround(std::ldexp(1.0, KernelConfig::kInvNpupilFrac) / c.n_pupil));
  const double tol_lsb = spec.tol_m / s.grid.wavelength * std::ldexp(1.0, spec.angle_bits);
  c.tol_sq_n = static_cast<std::uint64_t>(std::ceil(tol_lsb * tol_lsb * c.n_pupil));
  return t;
}

namespace {

std::string hex_word(std::int64_t v, int bits) {
  const std::uint64_t mask = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
  std::ostringstream s;
  s << std::hex << std::setw((bits + 3) / 4) << std::setfill('0') << (static_cast<std::uint64_t>(v) & mask);
  return s.str();
}

std::ofstream open_out(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  return f;
}

void write_twiddle_lines(const std::vector<std::int64_t>& re, const std::vector<std::int64_t>& im, int wc,
                         const std::string& file, const std::string& name) {
  auto f = open_out(file);
  f << "// " << name << ": W_N^k, k = 0.." << re.size() - 1 << ", {im, re} fixed<" << wc << ",2> each\n";
  for (std::size_t k = 0; k < re.size(); ++k) f << hex_word(im[k], wc) << hex_word(re[k], wc) << "\n";
}

}  // namespace

std::string write_twiddle_mem(int n, int coef_bits, const std::string& dir) {
  std::vector<std::int64_t> re, im;
  twiddle_words(n, coef_bits, re, im);
  const std::string file = dir + "/n" + std::to_string(n) + "_c" + std::to_string(coef_bits) + "_twiddle.mem";
  write_twiddle_lines(re, im, coef_bits, file, "N = " + std::to_string(n));
  return file;
}

std::vector<std::string> write_mem_files(const TableWords& t, const std::string& dir, const std::string& name) {
  std::vector<std::string> paths;
  const int wc = t.coef_bits;
  auto path = [&](const char* what) {
    paths.push_back(dir + "/" + name + "_" + what + ".mem");
    return paths.back();
  };
  write_twiddle_lines(t.twiddle_re, t.twiddle_im, wc, path("twiddle"), name);
  {
    auto f = open_out(path("transfer"));
    f << "// " << name << ": " << t.transfer_re.size() << " steps x " << t.n
      << " bins, bit-reversed order, {im, re} fixed<" << wc << ",2> each\n";
    for (std::size_t s = 0; s < t.transfer_re.size(); ++s)
      for (int i = 0; i < t.n; ++i) f << hex_word(t.transfer_im[s][i], wc) << hex_word(t.transfer_re[s][i], wc) << "\n";
  }
  {
    auto f = open_out(path("pupil"));
    f << "// " << name << ": " << t.n << " rows of " << t.n << " bits, bit x = column x\n";
    for (int y = 0; y < t.n; ++y) {
      std::string row;
      for (int d = t.n / 4 - 1; d >= 0; --d) {
        int nib = 0;
        for (int b = 0; b < 4; ++b) nib |= t.pupil[std::size_t(y) * t.n + d * 4 + b] << b;
        row += "0123456789abcdef"[nib];
      }
      f << row << "\n";
    }
  }
  {
    auto f = open_out(path("cordic"));
    f << "// " << name << ": atan(2^-i) in turns, " << t.cordic_angle_frac << " fraction bits (" << t.cordic_angles.size()
      << " words), then 1/K with " << t.gain_bits << " and 1/K^2 with " << kInvGain2Frac << " fraction bits\n";
    for (std::int64_t a : t.cordic_angles) f << hex_word(a, t.cordic_angle_frac) << "\n";
    f << hex_word(t.cordic_inv_gain, t.gain_bits) << "\n";
    f << hex_word(t.cordic_inv_gain2, kInvGain2Frac) << "\n";
  }
  {
    auto f = open_out(path("config"));
    const KernelConfig& c = t.config;
    f << "// " << name << ": planes, max_iter, crop_lo, crop_hi, n_pupil, inv_npupil (40 frac bits), tol_sq_n (64-bit words)\n";
    for (std::uint64_t w : {std::uint64_t(c.planes), std::uint64_t(c.max_iter), std::uint64_t(c.crop_lo),
                            std::uint64_t(c.crop_hi), std::uint64_t(c.n_pupil), c.inv_npupil, c.tol_sq_n})
      f << hex_word(static_cast<std::int64_t>(w), 64) << "\n";
  }
  return paths;
}

void write_cpp_tables(const TableWords& t, const std::string& path, const std::string& name) {
  auto f = open_out(path);
  auto arr = [&](const char* type, const char* var, const std::vector<std::int64_t>& v) {
    f << "inline constexpr " << type << " " << var << "[" << v.size() << "] = {";
    for (std::size_t i = 0; i < v.size(); ++i) f << (i % 12 == 0 ? "\n    " : " ") << v[i] << ",";
    f << "\n};\n";
  };
  f << "// GENERATED by nlcwfs_gen_tables (hls/gen/table_gen.cpp) -- do not edit.\n"
    << "// Configuration '" << name << "': N = " << t.n << ", coefficient bits " << t.coef_bits << ".\n"
    << "#pragma once\n#include <cstdint>\n\nnamespace nlcwfs::hls::generated::" << name << " {\n\n"
    << "inline constexpr int kN = " << t.n << ";\ninline constexpr int kCoefBits = " << t.coef_bits << ";\n"
    << "inline constexpr int kSteps = " << t.transfer_re.size() << ";\n";
  arr("std::int64_t", "kTwiddleRe", t.twiddle_re);
  arr("std::int64_t", "kTwiddleIm", t.twiddle_im);
  std::vector<std::int64_t> tre, tim, pupil(t.pupil.begin(), t.pupil.end());
  for (std::size_t s = 0; s < t.transfer_re.size(); ++s) {
    tre.insert(tre.end(), t.transfer_re[s].begin(), t.transfer_re[s].end());
    tim.insert(tim.end(), t.transfer_im[s].begin(), t.transfer_im[s].end());
  }
  arr("std::int64_t", "kTransferRe", tre);
  arr("std::int64_t", "kTransferIm", tim);
  arr("std::uint8_t", "kPupil", pupil);
  arr("std::int64_t", "kCordicAngles", t.cordic_angles);
  const KernelConfig& c = t.config;
  f << "inline constexpr int kCordicAngleFrac = " << t.cordic_angle_frac << ";\n"
    << "inline constexpr std::int64_t kCordicInvGain = " << t.cordic_inv_gain << ";\n"
    << "inline constexpr int kGainBits = " << t.gain_bits << ";\n"
    << "inline constexpr int kPlanes = " << c.planes << ";\ninline constexpr int kMaxIter = " << c.max_iter << ";\n"
    << "inline constexpr int kCropLo = " << c.crop_lo << ";\ninline constexpr int kCropHi = " << c.crop_hi << ";\n"
    << "inline constexpr int kNPupil = " << c.n_pupil << ";\n"
    << "inline constexpr std::uint64_t kInvNPupil = " << c.inv_npupil << "ull;\n"
    << "inline constexpr std::uint64_t kTolSqN = " << c.tol_sq_n << "ull;\n"
    << "\n}  // namespace nlcwfs::hls::generated::" << name << "\n";
}

}  // namespace nlcwfs::hls
