// The tables compiled in at build time (build/hls/generated/*.hpp, written
// by nlcwfs_gen_tables) are the words the host generates at run time with
// the same functions; the CORDIC words are fixedpoint/'s; the bit-reversed
// transfer table is H in FFT order permuted; the .mem files exist.
#include <gtest/gtest.h>

#include <filesystem>

#include "fixedpoint/cordic_table.hpp"
#include "hls/generated/default_dr4.hpp"
#include "hls/generated/default_dr8.hpp"
#include "hls/relax.hpp"
#include "hls_test_util.hpp"
#include "model/propagator.hpp"

namespace nlcwfs::hls {
namespace {

template <class G>
void same_words(double d_r0) {
  TableSpec spec;
  spec.setup = test::design_setup(d_r0);
  const TableWords t = generate_tables(spec);
  ASSERT_EQ(t.n, G::kN);
  ASSERT_EQ(t.coef_bits, G::kCoefBits);
  ASSERT_EQ(int(t.transfer_re.size()), G::kSteps);
  for (int k = 0; k < t.n / 2; ++k) {
    ASSERT_EQ(t.twiddle_re[k], G::kTwiddleRe[k]) << k;
    ASSERT_EQ(t.twiddle_im[k], G::kTwiddleIm[k]) << k;
  }
  for (int s = 0; s < G::kSteps; ++s)
    for (int i = 0; i < t.n; ++i) {
      ASSERT_EQ(t.transfer_re[s][i], G::kTransferRe[s * t.n + i]);
      ASSERT_EQ(t.transfer_im[s][i], G::kTransferIm[s * t.n + i]);
    }
  for (int i = 0; i < t.n * t.n; ++i) ASSERT_EQ(t.pupil[i], G::kPupil[i]) << i;
  for (int i = 0; i < 16; ++i) EXPECT_EQ(G::kCordicAngles[i], fx::cordic_angle_raw(i, G::kCordicAngleFrac));
  EXPECT_EQ(t.cordic_inv_gain, G::kCordicInvGain);
  EXPECT_EQ(t.cordic_inv_gain2, inv_gain2_raw<VariantParams<128>>());
  EXPECT_EQ(t.cordic_inv_gain2, 96667);  // round(2^18 / K_16^2), K_16 = 1.6467602
  EXPECT_EQ(t.config.crop_lo, G::kCropLo);
  EXPECT_EQ(t.config.crop_hi, G::kCropHi);
  EXPECT_EQ(t.config.n_pupil, G::kNPupil);
  EXPECT_EQ(t.config.inv_npupil, G::kInvNPupil);
  EXPECT_EQ(t.config.tol_sq_n, G::kTolSqN);
}

struct Dr4 {
#define NS generated::default_dr4
  static constexpr int kN = NS::kN, kCoefBits = NS::kCoefBits, kSteps = NS::kSteps;
  static constexpr const std::int64_t* kTwiddleRe = NS::kTwiddleRe;
  static constexpr const std::int64_t* kTwiddleIm = NS::kTwiddleIm;
  static constexpr const std::int64_t* kTransferRe = NS::kTransferRe;
  static constexpr const std::int64_t* kTransferIm = NS::kTransferIm;
  static constexpr const std::uint8_t* kPupil = NS::kPupil;
  static constexpr const std::int64_t* kCordicAngles = NS::kCordicAngles;
  static constexpr int kCordicAngleFrac = NS::kCordicAngleFrac, kCropLo = NS::kCropLo, kCropHi = NS::kCropHi,
                       kNPupil = NS::kNPupil;
  static constexpr std::int64_t kCordicInvGain = NS::kCordicInvGain;
  static constexpr std::uint64_t kInvNPupil = NS::kInvNPupil, kTolSqN = NS::kTolSqN;
#undef NS
};
struct Dr8 {
#define NS generated::default_dr8
  static constexpr int kN = NS::kN, kCoefBits = NS::kCoefBits, kSteps = NS::kSteps;
  static constexpr const std::int64_t* kTwiddleRe = NS::kTwiddleRe;
  static constexpr const std::int64_t* kTwiddleIm = NS::kTwiddleIm;
  static constexpr const std::int64_t* kTransferRe = NS::kTransferRe;
  static constexpr const std::int64_t* kTransferIm = NS::kTransferIm;
  static constexpr const std::uint8_t* kPupil = NS::kPupil;
  static constexpr const std::int64_t* kCordicAngles = NS::kCordicAngles;
  static constexpr int kCordicAngleFrac = NS::kCordicAngleFrac, kCropLo = NS::kCropLo, kCropHi = NS::kCropHi,
                       kNPupil = NS::kNPupil;
  static constexpr std::int64_t kCordicInvGain = NS::kCordicInvGain;
  static constexpr std::uint64_t kInvNPupil = NS::kInvNPupil, kTolSqN = NS::kTolSqN;
#undef NS
};

TEST(HlsTables, CompiledInEqualsRunTime) {
  same_words<Dr4>(4.0);
  same_words<Dr8>(8.0);
}

TEST(HlsTables, TransferIsBitReversedH) {
  TableSpec spec;
  spec.setup = test::design_setup(4.0);
  const TableWords t = generate_tables(spec);
  const Eigen::ArrayXcd h = transfer_1d(spec.setup.grid, spec.setup.planes[0]);
  const double lsb = std::ldexp(1.0, -(t.coef_bits - 2));
  for (int i = 0; i < t.n; ++i) {
    const int k = bit_reverse(i, 5);
    EXPECT_LE(std::abs(t.transfer_re[0][i] * lsb - h(k).real()), lsb / 2) << i;
    EXPECT_LE(std::abs(t.transfer_im[0][i] * lsb - h(k).imag()), lsb / 2) << i;
  }
  EXPECT_EQ(bit_reverse(1, 5), 16);
  EXPECT_EQ(bit_reverse(6, 5), 12);
}

TEST(HlsTables, MemFilesWritten) {
  for (const char* cfg : {"default_dr4", "default_dr8"})
    for (const char* what : {"twiddle", "transfer", "pupil", "cordic", "config"}) {
      const std::filesystem::path p =
          std::filesystem::path(NLCWFS_HLS_GENERATED_DIR) / (std::string(cfg) + "_" + what + ".mem");
      EXPECT_TRUE(std::filesystem::exists(p)) << p;
    }
}

}  // namespace
}  // namespace nlcwfs::hls
