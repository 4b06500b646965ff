// Least-squares phase unwrapping (Ghiglia & Romero 1994; Ghiglia & Pritt 1998
// ch. 5). See unwrap.hpp for the contract.
//
// Formulation used by both solvers, on the positive semidefinite side:
//   minimise  E(phi) = 1/2 sum over neighbour pairs (a, b) of w_ab (phi_b - phi_a - D_ab)^2,
//   D_ab = wrap(psi_b - psi_a),
// whose normal equations are A phi = c with A = -div(W grad) and
// c = -div(W D). With all w = 1 (unweighted), A is the Neumann 5-point
// Laplacian negated, which the DCT-II diagonalises: eigenvalue
// 4 - 2 cos(pi k / rows) - 2 cos(pi l / cols), zero only at DC (the piston,
// which we set to 0). This is Ghiglia & Romero's rho / (2cos + 2cos - 4) with
// the sign moved to both sides.
// The weighted problem is solved by conjugate gradients preconditioned by the
// unweighted solve (Ghiglia & Pritt 5.3): the DCT solve is exact for the bulk of
// the pupil, so PCG only has to fix the edge, and converges in few iterations.
#include "model/constants.hpp"
#include "model/unwrap.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/dct.hpp"

namespace nlcwfs {

namespace {


std::string shape(const Image& a) { return std::to_string(a.rows()) + " x " + std::to_string(a.cols()); }

void check_finite(const Image& a, const char* who) {
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      if (!std::isfinite(a(r, c)))
        throw std::invalid_argument(std::string(who) + ": phase(" + std::to_string(r) + ", " + std::to_string(c) +
                                    ") = " + std::to_string(a(r, c)) + ": must be finite");
}

void check_size(const Image& a, const char* who) {
  if (a.rows() < 1 || a.cols() < 1)
    throw std::invalid_argument(std::string(who) + ": phase is " + shape(a) + ": needs at least 1 x 1");
}

// out := -div(W g) for edge values g given per pixel as the difference to the
// right (gx) and below (gy) neighbour, already multiplied by their weights.
// The last column of gx and last row of gy are ignored (no neighbour: the
// Neumann boundary).
void neg_divergence(const Image& gx, const Image& gy, Image& out) {
  const Eigen::Index R = gx.rows(), C = gx.cols();
  out.setZero(R, C);
  for (Eigen::Index r = 0; r < R; ++r)
    for (Eigen::Index c = 0; c + 1 < C; ++c) {
      out(r, c) -= gx(r, c);
      out(r, c + 1) += gx(r, c);
    }
  for (Eigen::Index r = 0; r + 1 < R; ++r)
    for (Eigen::Index c = 0; c < C; ++c) {
      out(r, c) -= gy(r, c);
      out(r + 1, c) += gy(r, c);
    }
}

// Exact inverse of the unweighted operator on zero-mean right-hand sides; the
// DC term is set to 0, so the result has zero mean.
class PoissonDct {
 public:
  PoissonDct(int rows, int cols) : dct_(rows, cols), inv_eig_(rows, cols) {
    for (int k = 0; k < rows; ++k)
      for (int l = 0; l < cols; ++l) {
        const double eig = 4.0 - 2.0 * std::cos(kPi * k / rows) - 2.0 * std::cos(kPi * l / cols);
        inv_eig_(k, l) = (k == 0 && l == 0) ? 0.0 : 1.0 / eig;
      }
  }
  void solve(Image& rhs) {  // in place
    dct_.forward(rhs);
    rhs *= inv_eig_;
    dct_.inverse(rhs);
  }

 private:
  Dct2 dct_;
  Image inv_eig_;
};

// Weighted differences of `phi` (or wrapped differences of the data) along x
// and y. wx/wy are the 0/1 edge weights.
void weighted_diffs(const Image& phi, const Image& wx, const Image& wy, bool wrap, Image& gx, Image& gy) {
  const Eigen::Index R = phi.rows(), C = phi.cols();
  gx.setZero(R, C);
  gy.setZero(R, C);
  for (Eigen::Index r = 0; r < R; ++r)
    for (Eigen::Index c = 0; c + 1 < C; ++c) {
      const double d = phi(r, c + 1) - phi(r, c);
      gx(r, c) = wx(r, c) * (wrap ? wrap_phase(d) : d);
    }
  for (Eigen::Index r = 0; r + 1 < R; ++r)
    for (Eigen::Index c = 0; c < C; ++c) {
      const double d = phi(r + 1, c) - phi(r, c);
      gy(r, c) = wy(r, c) * (wrap ? wrap_phase(d) : d);
    }
}

double dot(const Image& a, const Image& b) { return (a * b).sum(); }

}  // namespace

double wrap_phase(double a) {
  // remainder() gives [-pi, pi] exactly (no rounding in the reduction); move
  // the -pi end to +pi so the range is (-pi, pi].
  double r = std::remainder(a, 2.0 * kPi);
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

Image wrap_phase(const Image& a) { return a.unaryExpr([](double v) { return wrap_phase(v); }); }

Image unwrap_dct(const Image& wrapped) {
  check_size(wrapped, "unwrap_dct");
  check_finite(wrapped, "unwrap_dct");
  const Eigen::Index R = wrapped.rows(), C = wrapped.cols();
  const Image ones = Image::Ones(R, C);
  Image gx, gy, phi;
  weighted_diffs(wrapped, ones, ones, true, gx, gy);
  neg_divergence(gx, gy, phi);
  PoissonDct(static_cast<int>(R), static_cast<int>(C)).solve(phi);
  phi -= phi.mean();  // DC is already 0; this removes its rounding residue
  return phi;
}

namespace {

// The checks both weighted solvers share; `who` names the caller.
void check_weighted_inputs(const Image& wrapped, const Mask& mask, double tol, int max_iter, const char* who) {
  const std::string w(who);
  check_size(wrapped, who);
  if (mask.rows() != wrapped.rows() || mask.cols() != wrapped.cols())
    throw std::invalid_argument(w + ": mask is " + std::to_string(mask.rows()) + " x " +
                                std::to_string(mask.cols()) + ", phase is " + shape(wrapped) +
                                ": shapes must match");
  if (mask.count() == 0) throw std::invalid_argument(w + ": mask has 0 pixels set: needs at least 1");
  if (!(tol >= 0.0) || !std::isfinite(tol))
    throw std::invalid_argument(w + ": tol = " + std::to_string(tol) + ": must be finite and >= 0");
  if (max_iter < 1) throw std::invalid_argument(w + ": max_iter = " + std::to_string(max_iter) + ": must be >= 1");
  // Only the pixels in the mask must be finite: outside it the data are ignored.
  for (Eigen::Index r = 0; r < wrapped.rows(); ++r)
    for (Eigen::Index c = 0; c < wrapped.cols(); ++c)
      if (mask(r, c) && !std::isfinite(wrapped(r, c)))
        throw std::invalid_argument(w + ": phase(" + std::to_string(r) + ", " + std::to_string(c) + ") = " +
                                    std::to_string(wrapped(r, c)) + " inside the mask: must be finite");
}

}  // namespace

Image unwrap_weighted(const Image& wrapped, const Mask& mask, double tol, int max_iter, UnwrapStats* stats) {
  check_weighted_inputs(wrapped, mask, tol, max_iter, "unwrap_weighted");
  const Eigen::Index R = wrapped.rows(), C = wrapped.cols();
  // A difference counts only when both of its pixels are in the mask.
  Image wx = Image::Zero(R, C), wy = Image::Zero(R, C);
  for (Eigen::Index r = 0; r < R; ++r)
    for (Eigen::Index c = 0; c < C; ++c) {
      if (c + 1 < C && mask(r, c) && mask(r, c + 1)) wx(r, c) = 1.0;
      if (r + 1 < R && mask(r, c) && mask(r + 1, c)) wy(r, c) = 1.0;
    }
  return unwrap_weighted_edges(wrapped, mask, wx, wy, tol, max_iter, stats);
}

Image unwrap_weighted_edges(const Image& wrapped, const Mask& mask, const Image& wx, const Image& wy, double tol,
                            int max_iter, UnwrapStats* stats) {
  check_weighted_inputs(wrapped, mask, tol, max_iter, "unwrap_weighted_edges");
  const Eigen::Index R = wrapped.rows(), C = wrapped.cols();
  if (wx.rows() != R || wx.cols() != C || wy.rows() != R || wy.cols() != C)
    throw std::invalid_argument("unwrap_weighted_edges: phase is " + shape(wrapped) + ", weights " + shape(wx) +
                                " and " + shape(wy) + ": shapes must match");
  if (!wx.allFinite() || !wy.allFinite() || !(wx >= 0.0).all() || !(wy >= 0.0).all())
    throw std::invalid_argument("unwrap_weighted_edges: weights must be finite and >= 0");
  for (Eigen::Index r = 0; r < R; ++r)
    for (Eigen::Index c = 0; c < C; ++c) {
      const bool in_x = c + 1 < C && mask(r, c) && mask(r, c + 1), in_y = r + 1 < R && mask(r, c) && mask(r + 1, c);
      if ((!in_x && wx(r, c) != 0.0) || (!in_y && wy(r, c) != 0.0))
        throw std::invalid_argument("unwrap_weighted_edges: weight at (" + std::to_string(r) + ", " +
                                    std::to_string(c) + ") on an edge that leaves the mask: must be 0");
    }
  const long n_in = mask.count();
  // Data outside the mask never enter (all its weights are 0), but 0 * NaN
  // would; feed zeros there.
  const Image data = mask.select(wrapped, 0.0);

  Image gx, gy, rhs;
  weighted_diffs(data, wx, wy, true, gx, gy);
  neg_divergence(gx, gy, rhs);

  auto apply_a = [&](const Image& x, Image& out) {
    weighted_diffs(x, wx, wy, false, gx, gy);
    neg_divergence(gx, gy, out);
  };

  PoissonDct precond(static_cast<int>(R), static_cast<int>(C));
  Image phi = Image::Zero(R, C);
  Image res = rhs;
  const double res0 = std::sqrt(dot(res, res));
  int iterations = 0;
  if (res0 > 0.0) {
    Image z = res;
    precond.solve(z);
    Image p = z, q;
    double rz = dot(res, z);
    while (iterations < max_iter) {
      apply_a(p, q);
      const double pq = dot(p, q);
      if (!(pq > 0.0)) break;  // p in the null space of A: nothing left to fix
      const double alpha = rz / pq;
      phi += alpha * p;
      res -= alpha * q;
      ++iterations;
      if (std::sqrt(dot(res, res)) <= tol * res0) break;
      z = res;
      precond.solve(z);
      const double rz_next = dot(res, z);
      if (!(rz_next > 0.0)) break;
      p = z + (rz_next / rz) * p;
      rz = rz_next;
    }
  }

  if (stats) {
    // Report the true residual, not the recursively updated one, which can
    // drift below it in rounding.
    Image ap;
    apply_a(phi, ap);
    stats->iterations = iterations;
    stats->relative_residual = res0 > 0.0 ? std::sqrt((rhs - ap).square().sum()) / res0 : 0.0;
  }

  // Zero mean over the mask, 0 outside: values outside are in A's null space.
  const double mean = mask.select(phi, 0.0).sum() / double(n_in);
  return mask.select(phi - mean, 0.0);
}

}  // namespace nlcwfs
