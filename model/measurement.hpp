// Measurement-plane images: what the detectors of an nlCWFS record.
//
// The truth is propagated on a grid K times finer than the detector (pitch
// dx/K, K N samples, same field of view) with the band-limited angular
// spectrum, then K x K blocks of intensity are summed to the detector pitch,
// so a result never rests on the simulator and the reconstructor sharing a
// grid (docs/architecture.md, "Physics"). Fine pixel m sits at ((m + 1/2)/K - (N + 1)/2) dx,
// which puts each K x K block's centre on its detector pixel's centre.
// Intensities are in photons per detector pixel; outside the detector crop
// they are 0 (not recorded).
#pragma once

#include <cstdint>
#include <vector>

#include "model/fft.hpp"
#include "model/noise.hpp"
#include "model/sensor.hpp"

namespace nlcwfs {

struct Measurement {
  std::vector<Image> intensities;  // one per plane, N x N, photons per pixel
  Image true_phase;                // pupil phase at the detector pitch (K x K block mean), rad
  Field true_field;                // pupil field at the detector pitch: amplitude on the pupil, true phase
};

// fine_phase: the pupil phase (rad) on the K N x K N grid of pitch dx/K.
Measurement simulate_measurement(const SensorSetup& setup, int oversample, const Image& fine_phase,
                                 FftBackend fft = FftBackend::kiss, const NoiseModel& noise = {});

// The truth of a measurement of fine_phase: its K x K block mean on the
// pupil (true_phase) and the pupil field with that phase (true_field).
void set_truth(Measurement& m, const SensorSetup& setup, int oversample, const Image& fine_phase);

// A measurement of one Kolmogorov screen (Fried parameter r0, no outer or
// inner scale: ScreenParams defaults otherwise) made by
// make_phase_screen(., seed) on fine_grid(setup, oversample), kiss FFT, no noise.
Measurement simulate_screen_measurement(const SensorSetup& setup, int oversample, double r0, std::uint64_t seed);

// The fine grid of oversampling K for a setup.
Grid fine_grid(const SensorSetup& setup, int oversample);

// The pupil mask on the fine grid, with the block-centred coordinates above.
Mask fine_pupil(const SensorSetup& setup, int oversample);

// Sum (intensities) or mean (phases) over K x K blocks.
Image bin_sum(const Image& fine, int k);
Image bin_mean(const Image& fine, int k);

}  // namespace nlcwfs
