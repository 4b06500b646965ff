// Least-squares unwrapping with branch cuts (Goldstein, Zebker & Werner 1988
// for the cuts; Ghiglia & Pritt 1998 ch. 5 for the weighted solve).
//
// Why: where the phase steps by more than pi between two neighbouring pixels,
// the wrapped differences around the two 2 x 2 loops that share that edge
// sum to +-2 pi (a residue pair). Unweighted or 0/1-weighted least squares
// then spreads the 2 pi error over the whole pupil (issue 9: 24 nm against a
// 0.5 nm wrapped residual on a 16 px pupil). Connecting each residue to its
// nearest opposite residue, or to the edge of the mask, by a cut and giving
// the differences the cut crosses a small weight puts the error on those
// edges: an isolated step above pi is then recovered exactly, because the
// one edge between two adjacent residues is the step itself.
//
// Pairing is greedy over all candidate connections, cheapest first; at
// equal cost, connections between two residues come before those to the
// edge. Why: a residue one loop from both its opposite and the edge was cut
// to the edge, which left its opposite uncut and the 2 pi error spread
// (docs/results.md, "Unwrapping": the fixed engine's seed 548, 20.94 nm
// against 8.68 nm wrapped). The cut weight is small but not 0, so the
// problem stays connected even where cuts run from edge to edge.
//
// The price of a connection (CutCost::phase, the default): crossing the
// wrapped difference d between two pixels costs 1 - |d| / pi, and a
// connection is the cheapest path (to another residue through loops inside
// the mask, or to the nearest loop outside it); connections costing more
// than max_cost = 1 are not cut. Why: a step above pi shows as a wrapped
// difference near pi, so its edges are cheap, while one crossing of flat
// phase costs 1 (as one loop did under the length rule). Priced by length, a
// pair 3 loops apart along three such steps lost to two 1-loop cuts to the
// pupil's edge, which left the three pixels beyond the steps 2 pi off
// (docs/results.md, "Unwrapping": the default configuration's seed 6, 34.61
// nm against 9.43 nm wrapped); priced by the phase the pair costs less and
// is cut. CutCost::length, the rule before (a pair costs its Manhattan
// distance, the edge its distance in loops, up to max_length = 1), is kept
// to compare: longer length limits broke stagnated reconstructions (many
// residues, 60 to 140 nm wrapped residual; lengths of 6 and more failed 2 to
// 5 of the 100 default-configuration screens of the plain loop). Where no
// connection is cheap enough, nothing is cut and the result is
// unwrap_weighted's, bit for bit.
#pragma once

#include "model/field.hpp"
#include "model/unwrap.hpp"

namespace nlcwfs {

struct CutStats {
  int residues = 0;    // loops inside the mask whose wrapped differences sum to a nonzero multiple of 2 pi
  int cut_edges = 0;   // differences given the cut weight
  UnwrapStats solve;   // the weighted least-squares solve
};

// Residue charge per 2 x 2 loop, (rows - 1) x (cols - 1): loop (r, c) has the
// corners (r, c), (r, c + 1), (r + 1, c + 1), (r + 1, c); 0 where a corner is
// outside the mask.
Eigen::ArrayXXi residues(const Image& wrapped, const Mask& mask);

// How a connection is priced (see the rule above).
enum class CutCost {
  length,  // loops crossed; the rule before the phase-following one, kept to compare
  phase,   // the phase-following cost (default)
};

// The longest connection the length rule cuts by default, in loops.
constexpr int kDefaultMaxCutLength = 1;

struct CutOptions {
  double weight = 1e-3;  // of a cut difference, in (0, 1]
  CutCost cost = CutCost::phase;
  // CutCost::length: connections of more loops are not cut; >= 1.
  int max_length = kDefaultMaxCutLength;
  // CutCost::phase: connections that cost more are not cut; > 0. The default,
  // 1, is the price of one crossing of a flat difference.
  double max_cost = 1.0;
};

// Zero mean over the mask, 0 outside (as unwrap_weighted).
Image unwrap_cuts(const Image& wrapped, const Mask& mask, const CutOptions& options, CutStats* stats = nullptr);
// The default rule with the given cut weight, in (0, 1].
Image unwrap_cuts(const Image& wrapped, const Mask& mask, double cut_weight = 1e-3, CutStats* stats = nullptr);

}  // namespace nlcwfs
