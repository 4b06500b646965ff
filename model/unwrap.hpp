// Least-squares phase unwrapping (Ghiglia & Pritt 1998). Both solvers find
// the phase whose discrete gradient best matches, in least squares, the
// wrapped differences of the input's neighbouring pixels.
// - unwrap_dct: unweighted, Neumann boundary; solved exactly by the DCT-II
//   Poisson solver.
// - unwrap_weighted: weights 0/1 from a mask (only differences between two
//   pupil pixels count): conjugate gradients preconditioned by the DCT solver.
// Both return a zero-mean solution (the LS solution is defined up to piston);
// for the weighted one the mean is taken over the mask and pixels outside the
// mask are 0.
#pragma once

#include "model/field.hpp"

namespace nlcwfs {

// wrap to (-pi, pi]
double wrap_phase(double a);
Image wrap_phase(const Image& a);

Image unwrap_dct(const Image& wrapped);

struct UnwrapStats {
  int iterations = 0;
  double relative_residual = 0.0;
};

Image unwrap_weighted(const Image& wrapped, const Mask& mask, double tol = 1e-12, int max_iter = 500,
                      UnwrapStats* stats = nullptr);

// The same solver with given edge weights: wx(r, c) weighs the difference
// between pixels (r, c) and (r, c + 1), wy(r, c) the one between (r, c) and
// (r + 1, c); weights must be >= 0 and 0 wherever an end of the edge is
// outside the mask (unwrap_weighted uses 1 on every edge inside it). The
// result is zero-mean over the mask, 0 outside.
Image unwrap_weighted_edges(const Image& wrapped, const Mask& mask, const Image& wx, const Image& wy,
                            double tol = 1e-12, int max_iter = 500, UnwrapStats* stats = nullptr);

}  // namespace nlcwfs
