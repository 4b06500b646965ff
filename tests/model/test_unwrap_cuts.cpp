// Checks of the branch-cut unwrapper (model/unwrap_cuts) and of it being the
// default behind score_reconstruction.
//
// The test phase: a smooth phase plus a cliff that fades in and out, a step
// of h(r) = 3.6 exp(-((r - r0) / 2)^2) rad between columns c0 - 1 and c0.
// Only on row r0 is h > pi: there the wrapped difference across the cliff is
// wrong by 2 pi, and the two loops that share that edge are a residue pair
// one loop apart. Plain least squares spreads the 2 pi error over the pupil
// (the failure of issue 9, docs/results.md "Unwrapping"); one cut between the
// pair puts it on that edge, which then carries weight 1e-3, so the phase
// comes back to within milliradians.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bench/issue9_setup.hpp"
#include "model/constants.hpp"
#include "model/design.hpp"
#include "model/evaluate.hpp"
#include "model/gs.hpp"
#include "model/measurement.hpp"
#include "model/phase_screen.hpp"
#include "model/metrics.hpp"
#include "model/pupil.hpp"
#include "model/unwrap.hpp"
#include "model/unwrap_cuts.hpp"

namespace nlcwfs {
namespace {

constexpr int kN = 32;
constexpr int kRow0 = 15, kCol0 = 17;  // centre row of the cliff, first column past it

double cliff(int r) { return 3.6 * std::exp(-std::pow((r - kRow0) / 2.0, 2)); }

Image cliff_phase() {
  Image p(kN, kN);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) {
      const double u = (c - 15.5) / 16.0, v = (r - 15.5) / 16.0;
      p(r, c) = 3.0 * u - 2.0 * v + 4.0 * (u * u + v * v) + (c >= kCol0 ? cliff(r) : 0.0);
    }
  return p;
}

Mask disk() {
  Mask m(kN, kN);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) m(r, c) = (r - 15.5) * (r - 15.5) + (c - 15.5) * (c - 15.5) <= 14.0 * 14.0;
  return m;
}

Image wrapped_of(const Image& p, const Mask& m) {
  Image w = p;
  for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = m(i) ? wrap_phase(p(i)) : 0.0;
  return w;
}

double max_err_piston_removed(const Image& a, const Image& b, const Mask& m) {
  const Image d = a - b;
  const double mean = m.select(d, 0.0).sum() / double(m.count());
  return m.select((d - mean).abs(), 0.0).maxCoeff();
}

TEST(UnwrapCuts, TheCliffHasOneAdjacentResiduePair) {
  const Mask m = disk();
  const Eigen::ArrayXXi q = residues(wrapped_of(cliff_phase(), m), m);
  EXPECT_EQ(q.abs().sum(), 2);
  EXPECT_EQ(q.sum(), 0);
  // The pair sits in the loop column kCol0 - 1, above and below the one edge
  // where the step exceeds pi.
  int rows_over_pi = 0;
  for (int r = 0; r < kN; ++r) rows_over_pi += cliff(r) > kPi;
  EXPECT_EQ(rows_over_pi, 1);
  EXPECT_NE(q(kRow0 - 1, kCol0 - 1), 0);
  EXPECT_NE(q(kRow0, kCol0 - 1), 0);
}

TEST(UnwrapCuts, RecoversThePhaseWherePlainLeastSquaresBreaks) {
  const Mask m = disk();
  const Image truth = cliff_phase(), w = wrapped_of(truth, m);
  const double plain = max_err_piston_removed(unwrap_weighted(w, m), truth, m);
  CutStats st;
  const double cut = max_err_piston_removed(unwrap_cuts(w, m, 1e-3, &st), truth, m);
  std::printf("max error: plain least squares %.3f rad, with cuts %.5f rad (%d residues, %d cut edges)\n", plain,
              cut, st.residues, st.cut_edges);
  EXPECT_GT(plain, 0.5);  // the old unwrapper's failure
  EXPECT_LT(cut, 0.01);
  EXPECT_EQ(st.residues, 2);
  EXPECT_EQ(st.cut_edges, 1);
}

TEST(UnwrapCuts, WithoutResiduesIsPlainLeastSquaresBitForBit) {
  const Mask m = disk();
  Image smooth = cliff_phase();
  for (int r = 0; r < kN; ++r)
    for (int c = kCol0; c < kN; ++c) smooth(r, c) -= cliff(r);
  const Image w = wrapped_of(smooth, m);
  ASSERT_EQ(residues(w, m).abs().sum(), 0);
  EXPECT_TRUE((unwrap_cuts(w, m) == unwrap_weighted(w, m)).all());
}

CutOptions length_rule(int max_length) {
  CutOptions o;
  o.cost = CutCost::length;
  o.max_length = max_length;
  return o;
}

TEST(UnwrapCuts, AtEqualLengthThePairWinsOverTheEdge) {
  // The cliff with one pixel above the pair taken out of the mask (a dark
  // pixel): the upper residue is then one loop from both its partner and the
  // mask's edge, the lower one two loops from the edge. Cutting the upper one
  // to the edge left the lower one uncut and the 2 pi error spread (the fixed
  // engine's seed 548, docs/results.md "Unwrapping"); the pair must win.
  // This is the length rule's tie; the phase-following rule (default) prices
  // the edge across the near-pi difference above the pair (0.05) below the
  // pair (0.21) and cuts both residues up to the dark pixel, through the
  // same step: the same phase.
  Mask m = disk();
  m(kRow0 - 2, kCol0 - 1) = false;
  const Image truth = cliff_phase(), w = wrapped_of(truth, m);
  const Eigen::ArrayXXi q = residues(w, m);
  ASSERT_EQ(q.abs().sum(), 2);
  ASSERT_NE(q(kRow0 - 1, kCol0 - 1), 0);
  ASSERT_NE(q(kRow0, kCol0 - 1), 0);
  CutStats st;
  const double cut = max_err_piston_removed(unwrap_cuts(w, m, length_rule(1), &st), truth, m);
  std::printf("max error with cuts by length %.5f rad (%d residues, %d cut edges)\n", cut, st.residues,
              st.cut_edges);
  EXPECT_EQ(st.cut_edges, 1);  // the one edge the pair shares
  EXPECT_LT(cut, 0.01);
  EXPECT_LT(max_err_piston_removed(unwrap_cuts(w, m), truth, m), 0.01);
}

// A cliff that is over pi on three rows, 4 exp(-((r - r1) / 3)^2) rad
// between columns c1 - 1 and c1 (0 left of it): its residue pair is 3 loops
// apart, in loop column c1 - 1.
Image long_cliff_phase(int r1, int c1) {
  Image p(kN, kN);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) p(r, c) = c >= c1 ? 4.0 * std::exp(-std::pow((r - r1) / 3.0, 2)) : 0.0;
  return p;
}

TEST(UnwrapCuts, TheLengthRuleCutsLongPairsOnlyWhenAllowed) {
  const Mask m = disk();
  const Image w = wrapped_of(long_cliff_phase(kRow0, kCol0), m);
  CutStats short_cuts, long_cuts;
  unwrap_cuts(w, m, length_rule(1), &short_cuts);
  unwrap_cuts(w, m, length_rule(8), &long_cuts);
  EXPECT_EQ(short_cuts.residues, 2);
  EXPECT_EQ(short_cuts.cut_edges, 0);
  EXPECT_EQ(long_cuts.cut_edges, 3);
}

TEST(UnwrapCuts, ThePhaseFollowingCutJoinsALongPairAcrossItsSteps) {
  // The three differences over pi wrap to near pi: crossing them costs
  // (h - pi) / pi each, 0.55 in all, under one flat crossing (1), so the
  // default rule cuts exactly those three edges and recovers the phase.
  const Mask m = disk();
  const Image truth = long_cliff_phase(kRow0, kCol0), w = wrapped_of(truth, m);
  CutStats st;
  const double err = max_err_piston_removed(unwrap_cuts(w, m, 1e-3, &st), truth, m);
  std::printf("long cliff: max error %.5f rad (%d residues, %d cut edges)\n", err, st.residues, st.cut_edges);
  EXPECT_EQ(st.residues, 2);
  EXPECT_EQ(st.cut_edges, 3);
  EXPECT_LT(err, 0.01);
}

TEST(UnwrapCuts, AtThePupilsEdgeTheLongPairWinsOverTwoShortCutsToTheEdge) {
  // Seed 6's defect (the next test) made synthetic: the long cliff at the
  // disk's left edge, between pixel columns 2 and 3, so both residues are 1
  // loop from the mask's edge and 3 loops from each other. The length rule
  // cuts each to the edge, whatever its limit (1 < 3), which leaves the
  // three steps over pi uncut: the pixels between the cuts come out 2 pi
  // off. Priced by the phase, each edge cut crosses a flat difference (1),
  // the pair 0.55: the pair is cut.
  const Mask m = disk();
  const int r1 = 16, c1 = 3;
  const Image truth = long_cliff_phase(r1, c1), w = wrapped_of(truth, m);
  const Eigen::ArrayXXi q = residues(w, m);
  ASSERT_EQ(q.abs().sum(), 2);
  ASSERT_NE(q(r1 - 2, c1 - 1), 0);
  ASSERT_NE(q(r1 + 1, c1 - 1), 0);
  ASSERT_FALSE(m(r1 - 2, c1 - 2) && m(r1 - 1, c1 - 2));  // the loops left of the residues are outside
  ASSERT_FALSE(m(r1 + 1, c1 - 2) && m(r1 + 2, c1 - 2));
  CutStats by_length, by_phase;
  const double old_err = max_err_piston_removed(unwrap_cuts(w, m, length_rule(3), &by_length), truth, m);
  const double err = max_err_piston_removed(unwrap_cuts(w, m, 1e-3, &by_phase), truth, m);
  std::printf("cliff at the edge: max error by length %.3f rad (%d cut edges), by phase %.5f rad (%d cut edges)\n",
              old_err, by_length.cut_edges, err, by_phase.cut_edges);
  EXPECT_EQ(by_length.cut_edges, 2);  // one to the edge from each residue
  EXPECT_GT(old_err, 3.0);            // 2 pi off between them
  EXPECT_EQ(by_phase.cut_edges, 3);
  // The three pixels left of the steps hang on the cut edges (weight 1e-3)
  // more than the middle of the pupil does: 0.02 rad measured.
  EXPECT_LT(err, 0.05);
}

TEST(UnwrapCuts, DeterministicBits) {
  const Mask m = disk();
  const Image w = wrapped_of(cliff_phase(), m);
  EXPECT_TRUE((unwrap_cuts(w, m) == unwrap_cuts(w, m)).all());
}

TEST(UnwrapCuts, ScoreReconstructionUsesTheCutsByDefault) {
  // The cliff phase as a perfect reconstruction: its wrapped residual is 0,
  // so the unwrapped one must be 0 too (it was not with plain least squares).
  SensorSetup setup;
  setup.grid = Grid{kN, 0.5 / 28.0, 532e-9};
  setup.diameter = 0.5;
  setup.planes = {1000.0};
  const Mask pupil = circular_mask(setup.grid, setup.diameter);
  Image truth = cliff_phase();
  truth = pupil.select(truth, 0.0);
  GsResult r;
  r.phase = wrapped_of(truth, pupil);
  r.field = pupil_field(setup, r.phase);
  Measurement m;
  m.true_phase = truth;
  m.true_field = pupil_field(setup, truth);
  ASSERT_GT(residues(r.phase, pupil).abs().sum(), 0) << "the test phase must hold residues in this pupil";
  const Score cuts = score_reconstruction(setup, r, m);
  const Score plain = score_reconstruction(setup, r, m, Unwrapper::least_squares);
  std::printf("residual: default %.3f nm, plain least squares %.3f nm, wrapped %.3f nm\n", cuts.rms_wfe_nm,
              plain.rms_wfe_nm, cuts.rms_wfe_wrapped_nm);
  EXPECT_LT(cuts.rms_wfe_wrapped_nm, 1e-6);
  EXPECT_LT(cuts.rms_wfe_nm, 0.5);
  EXPECT_GT(plain.rms_wfe_nm, 2.0 + 1.1 * plain.rms_wfe_wrapped_nm);  // issue 9's failed unwrap
}

TEST(UnwrapCuts, FixesIssue9sFailedScreen) {
  // Paper configuration (D/r0 = 4, planes -47, 47, -180, 180 km, grid fitted
  // to 180 km), K = 1, screen seed 524, FFTW as in bench_gs_methods: the
  // reconstruction is right (0.55 nm wrapped) and plain least squares made
  // 24.6 nm of it (docs/results.md, "Unwrapping").
  if (!fft_backend_available(FftBackend::fftw)) GTEST_SKIP() << "the screen was measured with FFTW";
  DesignInput in;
  in.d_r0 = 4.0;
  Design d = design_sensor(in);
  SensorSetup setup = sensor_from_design(d, in);
  setup.planes = {-47e3, 47e3, -180e3, 180e3};
  fit_grid(d, in, 180e3);
  setup.grid = Grid{d.n, d.dx, in.wavelength};
  setup.detector_px = std::min(d.detector_px, d.n);
  ScreenParams sp;
  sp.n = setup.grid.n;
  sp.dx = setup.grid.dx;
  sp.r0 = d.r0;
  const Measurement m = simulate_measurement(setup, 1, make_phase_screen(sp, 524), FftBackend::fftw);
  GsConfig cfg;
  cfg.fft = FftBackend::fftw;
  cfg.start = GsStart::flat;  // the reconstruction whose unwrap failed (the tilt start reaches another: 1.44 nm)
  const GsResult r = GsReconstructor(setup, cfg).run(m.intensities);
  const Score cuts = score_reconstruction(setup, r, m);
  const Score plain = score_reconstruction(setup, r, m, Unwrapper::least_squares);
  std::printf("seed 524: %d loops, default %.2f nm, plain least squares %.2f nm, wrapped %.2f nm\n", r.iterations,
              cuts.rms_wfe_nm, plain.rms_wfe_nm, cuts.rms_wfe_wrapped_nm);
  CutStats st;
  unwrap_cuts(r.phase, circular_mask(setup.grid, setup.diameter), 1e-3, &st);
  std::printf("seed 524: %d residues, %d cut edges\n", st.residues, st.cut_edges);
  EXPECT_EQ(st.residues, 2);  // one adjacent pair: one cut across the edge they share
  EXPECT_EQ(st.cut_edges, 1);
  EXPECT_GT(plain.rms_wfe_nm, 2.0 + 1.1 * plain.rms_wfe_wrapped_nm);  // failed with the old unwrapper
  EXPECT_LE(cuts.rms_wfe_nm, 2.0 + 1.1 * cuts.rms_wfe_wrapped_nm);
  EXPECT_LT(cuts.rms_wfe_nm, 1.0);
}

TEST(UnwrapCuts, Seed6UnwrapsWithThePhaseFollowingCuts) {
  // The default configuration's screen seed 6 (the N = 128 cosimulation's
  // failed unwrap before the phase-following rule, docs/results.md
  // "Unwrapping"): the truth at the detector's pitch is steeper than pi per
  // pixel on three rows at the pupil's edge, so its own wrapped phase holds
  // the residue pair the reconstruction holds, 3 loops apart and each one
  // loop from the edge. The length rule cut each to the edge (34.6 nm
  // against 9.4 nm wrapped); priced by the phase, the pair is cut across
  // the three steps.
  if (!fft_backend_available(FftBackend::fftw)) GTEST_SKIP() << "the screen was measured with FFTW";
  double r0 = 0;
  const SensorSetup base = bench::issue9_setup("default", r0);
  const Measurement m = bench::issue9_screens(base, r0, 4, 1, 6, FftBackend::fftw)[0];
  const Mask pupil = circular_mask(base.grid, base.diameter);
  const Eigen::ArrayXXi q = residues(wrapped_of(m.true_phase, pupil), pupil);
  EXPECT_EQ(q.abs().sum(), 2);
  EXPECT_EQ(q(62, 49), -1);
  EXPECT_EQ(q(65, 49), 1);
  for (int r = 63; r <= 65; ++r) EXPECT_GT(std::abs(m.true_phase(r, 50) - m.true_phase(r, 49)), kPi) << "row " << r;
  // The default method, planes far first as the design calculator lists them.
  SensorSetup s = base;
  std::vector<Image> frames;
  for (int i = 3; i >= 0; --i) {
    s.planes[std::size_t(3 - i)] = base.planes[std::size_t(i)];
    frames.push_back(m.intensities[std::size_t(i)]);
  }
  GsConfig cfg;
  cfg.fft = FftBackend::fftw;
  const GsResult r = GsReconstructor(s, cfg).run(frames);
  const Eigen::ArrayXXi qr = residues(r.phase, pupil);
  EXPECT_EQ(qr(62, 49), -1);
  EXPECT_EQ(qr(65, 49), 1);
  const Score sc = score_reconstruction(s, r, m);
  const Score by_length = score_reconstruction(s, r, m, Unwrapper::branch_cuts, 1);
  CutStats st;
  unwrap_cuts(r.phase, pupil, 1e-3, &st);
  std::printf("seed 6: %d loops, unwrapped %.2f nm (length rule %.2f nm), wrapped %.2f nm, %d residues, %d cut edges\n",
              r.iterations, sc.rms_wfe_nm, by_length.rms_wfe_nm, sc.rms_wfe_wrapped_nm, st.residues, st.cut_edges);
  EXPECT_LT(sc.rms_wfe_wrapped_nm, 10.0);  // a good reconstruction modulo 2 pi
  EXPECT_GT(by_length.rms_wfe_nm, 2.0 + 1.1 * by_length.rms_wfe_wrapped_nm);  // the length rule's failure
  EXPECT_LE(sc.rms_wfe_nm, 2.0 + 1.1 * sc.rms_wfe_wrapped_nm);
}

TEST(UnwrapWeightedEdges, UnitWeightsAreUnwrapWeightedAndBadWeightsAreRefused) {
  const Mask m = disk();
  const Image w = wrapped_of(cliff_phase(), m);
  Image wx = Image::Zero(kN, kN), wy = Image::Zero(kN, kN);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) {
      if (c + 1 < kN && m(r, c) && m(r, c + 1)) wx(r, c) = 1.0;
      if (r + 1 < kN && m(r, c) && m(r + 1, c)) wy(r, c) = 1.0;
    }
  EXPECT_TRUE((unwrap_weighted_edges(w, m, wx, wy) == unwrap_weighted(w, m)).all());
  Image bad = wx;
  bad(16, 16) = -1.0;
  EXPECT_THROW(unwrap_weighted_edges(w, m, bad, wy), std::invalid_argument);
  bad = wx;
  bad(0, 0) = 1.0;  // (0, 0) is outside the disk: an edge that leaves the mask
  EXPECT_THROW(unwrap_weighted_edges(w, m, bad, wy), std::invalid_argument);
  EXPECT_THROW(unwrap_weighted_edges(w, m, Image::Zero(kN, kN - 1), wy), std::invalid_argument);
}

TEST(UnwrapCuts, RejectsBadInputs) {
  const Mask m = disk();
  const Image w = wrapped_of(cliff_phase(), m);
  EXPECT_THROW(unwrap_cuts(w, m, 0.0), std::invalid_argument);
  EXPECT_THROW(unwrap_cuts(w, m, 1.5), std::invalid_argument);
  EXPECT_THROW(unwrap_cuts(w, m, CutOptions{1e-3, CutCost::length, 0, 1.0}), std::invalid_argument);
  EXPECT_THROW(unwrap_cuts(w, m, CutOptions{1e-3, CutCost::phase, 1, 0.0}), std::invalid_argument);
  EXPECT_THROW(unwrap_cuts(w, m, CutOptions{1e-3, CutCost::phase, 1, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(unwrap_cuts(w, m, CutOptions{0.0, CutCost::phase, 1, 1.0}), std::invalid_argument);
  EXPECT_THROW(unwrap_cuts(w, Mask::Constant(kN, kN - 1, true)), std::invalid_argument);
  Image bad = w;
  bad(16, 16) = std::nan("");
  EXPECT_THROW(unwrap_cuts(bad, m), std::invalid_argument);
}

}  // namespace
}  // namespace nlcwfs
