// The two reconstruction engines of the nlcwfs command, run on the same
// Simulation and scored by the same score_reconstruction:
//   double  model/ GsReconstructor, the accuracy reference;
//   fixed   hls/ reconstruct_fixed, the bit-accurate C model of the hardware
//           (its outcome goes through hls::as_gs_result).
// The fixed engine only exists for the grid sizes and word widths this build
// instantiates (hls/host_instances_*.cpp): check_fixed_supported says which.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "apps/nlcwfs/job.hpp"
#include "hls/host/host.hpp"

namespace nlcwfs::app {

// The --data-bits, --coef-bits and --cordic-iters flags and what they set.
struct WidthFlags {
  hls::FixedWidths widths;
  CLI::Option* data = nullptr;
  CLI::Option* coef = nullptr;
  CLI::Option* cordic = nullptr;
  bool given() const;              // any of the three on the command line (or in --config)
  std::string given_name() const;  // the first one given, e.g. "--data-bits"
};
void add_width_flags(CLI::App* cmd, WidthFlags& w);

// "double" or "fixed"; throws std::invalid_argument naming the value otherwise.
void check_engine(const std::string& engine);

// The engine and what goes with it: the width flags need the fixed engine,
// and the fixed engine always starts flat, so an initial phase needs the
// double one. initial_label names the initial phase given ("--initial
// 'p.fits'"); empty: none.
void check_engine_options(const std::string& engine, const WidthFlags& w, const std::string& initial_label);

// What the kernel and the RTL take of the GS method: an escape ratio of
// 2^(-s/2) (hls::KernelConfig::escape_shift_of throws for another, naming
// `who`'s value).
void check_kernel_method(const GsConfig& gs, const std::string& who);

// Throws std::invalid_argument when no fixed-point kernel is built for grid
// size n and these widths, naming what is allowed (the sizes built for the
// widths, the widths built at n); and when gs uses the GS variants (the
// default method does) and no kernel with the variant units is built there,
// naming the opt-out (--pupil-amplitude off --relax 1, the plain loop).
void check_fixed_supported(int n, const hls::FixedWidths& w, const GsConfig& gs);

// Every screen of sim through the fixed-point C model (flat start), scored
// like the double engine when the simulation has truth. progress_label
// empty: no progress line.
Reconstruction reconstruct_screens_fixed(const Simulation& sim, const GsConfig& gs, const hls::FixedWidths& w,
                                         const std::string& progress_label = "reconstructing screen (fixed)");

}  // namespace nlcwfs::app
