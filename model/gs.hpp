// Multi-plane Gerchberg-Saxton reconstruction (docs/architecture.md, "Physics" and "The GS loop as implemented"):
//
//   U := pupil support (flat phase guess, or a given initial field)
//   repeat until converged or max iterations:
//     for each plane k in loop order: U := propagate(U, z_k - z_prev)
//                                     U := sqrt(I_k) U / |U|  on the detector window
//     U := propagate(U, 0 - z_last);  U := U * pupil support
//     converged when the RMS over the pupil of the wavefront change < tol
//
// The transfer functions of the P + 1 steps are built once, in the
// constructor. Outside the detector window the field is left as propagated
// (nothing was measured there). The wavefront change is computed from
// arg(U_i conj(U_{i-1})), so 2 pi wraps do not count as change.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "model/fft.hpp"
#include "model/propagator.hpp"
#include "model/sensor.hpp"

namespace nlcwfs {

// Where the loop starts when run() is given no initial field: the flat
// phase, or the tilt of the planes' intensity centroids (model/tilt_start.hpp).
enum class GsStart { flat, centroid_tilt };

struct GsConfig {
  // The default relaxation of the amplitude replacement (docs/results.md,
  // "What became default, and what did not"). In the kernel it is the Q1.16
  // word KernelConfig::relax_word(kDefaultRelax).
  static constexpr double kDefaultRelax = 1.2;
  // The default stopping tolerance, m (docs/results.md, "The stopping rule"
  // and "The near planes": 6 nm with the design's near planes keeps the
  // default configuration's WFE and convergence targets in fewer loops than
  // 4 nm). In the kernel it is the tol_sq_n word hls::TableSpec derives from tol_m.
  static constexpr double kDefaultTol = 6e-9;

  double tol = kDefaultTol;  // RMS wavefront change between loops that ends the loop, m
  int max_iter = 20;
  // The stall rule (docs/results.md, "The stopping rule"): > 0 also ends the
  // loop, from the second loop on, when the change fails to fall by this
  // factor (change_k > stall_ratio change_{k-1}). 0: off. In [0, 10]. Not in
  // the kernel or the RTL (docs/architecture.md, section 8, says its cost);
  // hls::reconstruct_fixed refuses it (variant_in_use()).
  double stall_ratio = 0.0;
  // The escape relaxation (docs/results.md, "The tilt start and the escape
  // relaxation"): > 0 runs a loop at escape_relax instead of amplitude_relax
  // when the change of the loop before it failed to fall by this factor
  // (change_{k-1} > escape_ratio change_{k-2}), so that a screen on a plateau
  // leaves it; the next loop that falls returns to amplitude_relax. 0: off.
  // In [0, 10]. In the C model and the RTL too (hls::KernelConfig::
  // relax_escape, rtl/nlcwfs_frame_ctrl.sv), for q = 2^(-s/2). The default
  // 0.5 is part of the product's method (docs/results.md, "What became
  // default"); plain_loop() has it off.
  double escape_ratio = 0.5;
  double escape_relax = 1.5;  // in (0, 2)
  FftBackend fft = FftBackend::kiss;

  // Variants of the loop (issue 9). docs/results.md, "GS loop variants",
  // measures each. The default is the product's method (docs/results.md,
  // "What became default, and what did not"): the pupil amplitude reset with
  // the relaxed replacement, on the design calculator's far-first plane list
  // (model/design.hpp); plain_loop() is the plain loop above, bit for bit.
  // pupil_amplitude and amplitude_relax are also in hls/ and rtl/ (the GS
  // variant units, docs/architecture.md section 5); hls::reconstruct_fixed
  // refuses the others (variant_in_use()).
  //
  // Loop order: the setup's plane indices (0-based) in the order the loop
  // visits them, each once; empty: the setup's order. The constructor checks
  // it against the setup.
  std::vector<int> order;
  // The start phase (docs/results.md, "The tilt start and the escape
  // relaxation"): flat, or the centroids' tilt, the default (part of the
  // product's method; it needs planes at two distances at least: a setup
  // with one takes flat). In the C model and the RTL too (hls/tilt.hpp,
  // rtl/nlcwfs_tilt_rotator.sv). plain_loop() starts flat.
  GsStart start = GsStart::centroid_tilt;
  // Amplitude replacement on the whole grid, with amplitude 0 outside the
  // detector window (true), or on the window only (false).
  bool replace_whole_grid = false;
  // The pupil amplitude reset to the start amplitude every loop (true), or
  // kept as propagated (false).
  bool pupil_amplitude = true;
  // Relaxed replacement |U| := max(0, |U| + amplitude_relax (A - |U|)), phase
  // kept; 1 is the plain projection. In (0, 2).
  double amplitude_relax = kDefaultRelax;
  // Momentum on the pupil phase: phi := phi_GS + momentum wrap(phi_GS - phi_prev),
  // phi_prev the loop's input. In (-1, 2).
  double momentum = 0.0;
  // > 0: momentum chosen per loop as q / (1 - q), at most this, q the ratio
  // of the last two GS steps (0 where q >= 1); overrides `momentum` from the
  // third loop. In [0, 10].
  double momentum_adaptive_max = 0.0;
  // Heavy ball: phi := phi_GS + heavy_ball wrap(phi_prev - phi_prevprev). In (-1, 1).
  double heavy_ball = 0.0;
  // The convergence test on the GS step wrap(phi_GS - phi_prev) (true) or on
  // the change of the estimate, momentum included (false).
  bool change_of_gs_step = false;

  // The plain loop: every variant off (the defaults before issue 9's method
  // became the default); with tol = 1e-9 (the old stop) its results are the
  // old default's bit for bit. It keeps the default tol: a method, not a stop.
  static GsConfig plain_loop();

  void validate() const;
  // The first variant field set away from the plain loop ("order",
  // "momentum", ...), or empty for the plain loop: the fixed-point engine
  // refuses a config that names one it does not have.
  std::string variant_in_use() const;
};

struct GsStep {
  double change_m = 0;    // RMS wavefront change over the pupil
  double residual_m = 0;  // RMS wrapped residual over the inner 95% pupil, piston removed (NaN without truth)
};

struct GsResult {
  Field field;             // pupil-plane field estimate
  Image phase;             // its phase, rad in (-pi, pi], 0 outside the pupil
  int iterations = 0;
  bool converged = false;  // the change fell below tol
  bool stalled = false;    // the stall rule ended the loop (GsConfig::stall_ratio)
  int escape_loops = 0;    // loops run at GsConfig::escape_relax
  std::vector<GsStep> history;
  long negative_pixels = 0;  // measured intensities < 0 (read noise) taken as 0 in the amplitude
  double seconds = 0;
};

class GsReconstructor {
 public:
  GsReconstructor(const SensorSetup& setup, const GsConfig& config);

  // intensities: one N x N image per plane, in the setup's plane order.
  // initial: optional starting pupil field (else the support with flat phase).
  // true_phase: optional, to record the residual of every iteration.
  GsResult run(const std::vector<Image>& intensities, const Field* initial = nullptr,
               const Image* true_phase = nullptr) const;

  // One loop: P propagations with replacement, the return, the support.
  // amplitudes: sqrt of the intensities. Public so the benchmark can time it.
  void iterate(Field& u, const std::vector<Image>& amplitudes) const;

  const Mask& pupil() const { return pupil_; }
  // The start amplitude: sqrt(sum over the window of A_1^2 / n_pupil).
  double start_amplitude(const std::vector<Image>& amplitudes) const;
  const SensorSetup& setup() const { return setup_; }

 private:
  SensorSetup setup_;
  GsConfig config_;
  Mask pupil_, inner_, window_;
  std::unique_ptr<Fft2> fft_;
  std::vector<int> order_;         // the planes in loop order
  std::vector<Propagator> steps_;  // z_1 - 0, z_2 - z_1, ..., 0 - z_P in loop order

  // One loop; a0 is the pupil amplitude when config_.pupil_amplitude is set.
  void loop(Field& u, const std::vector<Image>& amplitudes, double a0, double relax) const;
  std::vector<std::pair<int, int>> pupil_span_;  // per row, the pupil's pixels [x0, x1)
};

}  // namespace nlcwfs
