// Branch cuts between residues, then the edge-weighted least-squares solve of
// model/unwrap (see unwrap_cuts.hpp for why and how the cuts are chosen).
//
// Geometry: loop (r, c) is the 2 x 2 block of pixels with top-left (r, c).
// Moving from loop (r, c) to loop (r, c + 1) crosses the difference between
// pixels (r, c + 1) and (r + 1, c + 1), which is wy(r, c + 1); moving from
// loop (r, c) to loop (r + 1, c) crosses the one between (r + 1, c) and
// (r + 1, c + 1), which is wx(r + 1, c).
#include "model/unwrap_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>  // std::labs
#include <deque>
#include <functional>  // std::greater
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "model/constants.hpp"

namespace nlcwfs {

Eigen::ArrayXXi residues(const Image& wrapped, const Mask& mask) {
  if (mask.rows() != wrapped.rows() || mask.cols() != wrapped.cols())
    throw std::invalid_argument("residues: mask is " + std::to_string(mask.rows()) + " x " +
                                std::to_string(mask.cols()) + ", phase is " + std::to_string(wrapped.rows()) +
                                " x " + std::to_string(wrapped.cols()) + ": shapes must match");
  const Eigen::Index R = wrapped.rows(), C = wrapped.cols();
  Eigen::ArrayXXi q = Eigen::ArrayXXi::Zero(std::max<Eigen::Index>(R - 1, 0), std::max<Eigen::Index>(C - 1, 0));
  for (Eigen::Index r = 0; r + 1 < R; ++r)
    for (Eigen::Index c = 0; c + 1 < C; ++c) {
      if (!(mask(r, c) && mask(r, c + 1) && mask(r + 1, c + 1) && mask(r + 1, c))) continue;
      const double s = wrap_phase(wrapped(r, c + 1) - wrapped(r, c)) +
                       wrap_phase(wrapped(r + 1, c + 1) - wrapped(r, c + 1)) +
                       wrap_phase(wrapped(r + 1, c) - wrapped(r + 1, c + 1)) +
                       wrap_phase(wrapped(r, c) - wrapped(r + 1, c));
      q(r, c) = static_cast<int>(std::lround(s / (2.0 * kPi)));
    }
  return q;
}

namespace {

struct Cutter {
  Image& wx;
  Image& wy;
  double weight;
  int cut = 0;

  void mark(double& w) {
    if (w == 1.0) {
      w = weight;
      ++cut;
    }
  }
  // Cross from loop (r, c) to its neighbour (r + dr, c + dc), |dr| + |dc| = 1.
  // Loops may be -1 or one past the last (outside the grid): edges there do
  // not exist.
  void cross(long r, long c, int dr, int dc) {
    const long R = wx.rows(), C = wx.cols();
    if (dc != 0) {  // the difference between pixels (r, cc) and (r + 1, cc)
      const long cc = dc > 0 ? c + 1 : c;
      if (r >= 0 && r + 1 < R && cc >= 0 && cc < C) mark(wy(r, cc));
    } else {  // the difference between pixels (rr, c) and (rr, c + 1)
      const long rr = dr > 0 ? r + 1 : r;
      if (rr >= 0 && rr < R && c >= 0 && c + 1 < C) mark(wx(rr, c));
    }
  }
};

// One entry per unit of charge.
struct Res {
  long r, c;
  int sign;
};

// The length rule: connections priced by the loops they cross (pairs by
// their Manhattan distance, cut along the row and then the column; the edge
// by breadth-first search).
void cut_by_length(const std::vector<Res>& res, const Mask& mask, long LR, long LC, int max_length, Cutter& cut) {
  // Distance of every loop to the nearest loop not inside the mask, on a grid
  // padded by one loop all round (the padding is outside): multi-source BFS,
  // with each loop's step towards the edge.
  const long PR = LR + 2, PC = LC + 2;
  auto inside = [&](long r, long c) {  // padded coordinates
    const long lr = r - 1, lc = c - 1;
    if (lr < 0 || lc < 0 || lr >= LR || lc >= LC) return false;
    return bool(mask(lr, lc) && mask(lr, lc + 1) && mask(lr + 1, lc + 1) && mask(lr + 1, lc));
  };
  std::vector<int> dist(std::size_t(PR * PC), -1), step(std::size_t(PR * PC), -1);
  const int dr4[4] = {0, 0, 1, -1}, dc4[4] = {1, -1, 0, 0};
  std::deque<long> queue;
  for (long r = 0; r < PR; ++r)
    for (long c = 0; c < PC; ++c)
      if (!inside(r, c)) {
        dist[std::size_t(r * PC + c)] = 0;
        queue.push_back(r * PC + c);
      }
  while (!queue.empty()) {
    const long i = queue.front();
    queue.pop_front();
    const long r = i / PC, c = i % PC;
    for (int d = 0; d < 4; ++d) {
      const long nr = r + dr4[d], nc = c + dc4[d];
      if (nr < 0 || nc < 0 || nr >= PR || nc >= PC) continue;
      const std::size_t j = std::size_t(nr * PC + nc);
      if (dist[j] >= 0) continue;
      dist[j] = dist[std::size_t(i)] + 1;
      step[j] = d ^ 1;  // from (nr, nc) back towards (r, c): the opposite direction
      queue.push_back(long(j));
    }
  }

  // Candidate connections up to max_length, shortest first: (length, a, b),
  // b = -1 for the edge. Longer ones would never be cut; leaving them out
  // keeps the list short on stagnated screens with many residues, and does
  // not change the order of the rest (the sort is stable).
  std::vector<std::tuple<long, int, int>> cand;
  for (int a = 0; a < int(res.size()); ++a) {
    const long to_edge = dist[std::size_t((res[a].r + 1) * PC + res[a].c + 1)];
    if (to_edge <= max_length) cand.emplace_back(to_edge, a, -1);
    for (int b = a + 1; b < int(res.size()); ++b) {
      const long len = std::labs(res[a].r - res[b].r) + std::labs(res[a].c - res[b].c);
      if (res[a].sign != res[b].sign && len <= max_length) cand.emplace_back(len, a, b);
    }
  }
  // At equal length a pair comes before a connection to the edge: a residue
  // next to both its opposite and the edge must pair, or the opposite one is
  // left uncut (docs/results.md, "Unwrapping": the fixed engine's seed 548).
  std::stable_sort(cand.begin(), cand.end(), [](const auto& x, const auto& y) {
    const bool x_edge = std::get<2>(x) < 0, y_edge = std::get<2>(y) < 0;
    return std::get<0>(x) != std::get<0>(y) ? std::get<0>(x) < std::get<0>(y) : (!x_edge && y_edge);
  });
  std::vector<bool> done(res.size(), false);
  for (const auto& [len, a, b] : cand) {
    if (done[std::size_t(a)] || (b >= 0 && done[std::size_t(b)])) continue;
    done[std::size_t(a)] = true;
    long r = res[a].r, c = res[a].c;
    if (b >= 0) {
      done[std::size_t(b)] = true;
      // Along the row first, then the column.
      while (c != res[b].c) {
        const int dc = res[b].c > c ? 1 : -1;
        cut.cross(r, c, 0, dc);
        c += dc;
      }
      while (r != res[b].r) {
        const int dr = res[b].r > r ? 1 : -1;
        cut.cross(r, c, dr, 0);
        r += dr;
      }
    } else {
      // Down the BFS steps to the nearest loop outside the mask.
      long pr = r + 1, pc = c + 1;
      while (dist[std::size_t(pr * PC + pc)] > 0) {
        const int d = step[std::size_t(pr * PC + pc)];
        cut.cross(pr - 1, pc - 1, dr4[d], dc4[d]);
        pr += dr4[d];
        pc += dc4[d];
      }
    }
  }
}

// The phase-following rule. Crossing the difference d between two pixels
// costs 1 - |d| / pi: 1 across flat phase, near 0 where |d| is near pi,
// which is where a step above pi shows (its wrapped difference is near pi
// with the wrong sign; docs/results.md, "Unwrapping"). Connections are
// the cheapest paths (Dijkstra on the loops: to the edge from every loop
// outside the mask at once; between two residues through loops inside the
// mask only), taken greedily, cheapest first, pairs before the edge at
// equal cost, up to max_cost.
void cut_by_phase(const std::vector<Res>& res, const Image& wrapped, const Mask& mask, long LR, long LC,
                  double max_cost, Cutter& cut) {
  const long PR = LR + 2, PC = LC + 2, R = wrapped.rows(), C = wrapped.cols();
  auto inside = [&](long i) {  // padded node index
    const long lr = i / PC - 1, lc = i % PC - 1;
    if (lr < 0 || lc < 0 || lr >= LR || lc >= LC) return false;
    return bool(mask(lr, lc) && mask(lr, lc + 1) && mask(lr + 1, lc + 1) && mask(lr + 1, lc));
  };
  const int dr4[4] = {0, 0, 1, -1}, dc4[4] = {1, -1, 0, 0};
  // The price of crossing from node i in direction d (Cutter::cross's edge);
  // 0 where the edge does not exist (between two loops outside the mask).
  auto price = [&](long i, int d) {
    const long r = i / PC - 1, c = i % PC - 1;
    long ra, ca, rb, cb;
    if (dc4[d] != 0) {
      ra = r, rb = r + 1, ca = cb = dc4[d] > 0 ? c + 1 : c;
    } else {
      ra = rb = dr4[d] > 0 ? r + 1 : r, ca = c, cb = c + 1;
    }
    if (ra < 0 || ca < 0 || rb >= R || cb >= C || !mask(ra, ca) || !mask(rb, cb)) return 0.0;
    return 1.0 - std::abs(wrap_phase(wrapped(rb, cb) - wrapped(ra, ca))) / kPi;
  };
  auto neighbour = [&](long i, int d) -> long {
    const long r = i / PC + dr4[d], c = i % PC + dc4[d];
    return r < 0 || c < 0 || r >= PR || c >= PC ? -1 : r * PC + c;
  };
  using Item = std::pair<double, long>;
  const double inf = std::numeric_limits<double>::infinity();

  // Cost to the edge, and each loop's step towards it.
  std::vector<double> edge(std::size_t(PR * PC), inf);
  std::vector<int> step(std::size_t(PR * PC), -1);
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (long i = 0; i < PR * PC; ++i)
    if (!inside(i)) {
      edge[std::size_t(i)] = 0.0;
      heap.emplace(0.0, i);
    }
  while (!heap.empty()) {
    const auto [d0, i] = heap.top();
    heap.pop();
    if (d0 > edge[std::size_t(i)] || d0 > max_cost) continue;
    for (int d = 0; d < 4; ++d) {
      const long j = neighbour(i, d);
      if (j < 0 || !inside(j)) continue;
      const double dj = d0 + price(i, d);
      if (dj < edge[std::size_t(j)]) {
        edge[std::size_t(j)] = dj;
        step[std::size_t(j)] = d ^ 1;  // from j back towards i
        heap.emplace(dj, j);
      }
    }
  }

  // Cheapest paths from one node through loops inside the mask, up to
  // max_cost; from[] holds each reached node's step back towards the source.
  std::vector<double> cost(std::size_t(PR * PC), inf);
  std::vector<int> from(std::size_t(PR * PC), -1);
  std::vector<long> touched;
  auto search = [&](long source, auto&& visit) {
    for (long i : touched) cost[std::size_t(i)] = inf, from[std::size_t(i)] = -1;
    touched.assign(1, source);
    cost[std::size_t(source)] = 0.0;
    heap.emplace(0.0, source);
    while (!heap.empty()) {
      const auto [d0, i] = heap.top();
      heap.pop();
      if (d0 > cost[std::size_t(i)]) continue;
      visit(i, d0);
      for (int d = 0; d < 4; ++d) {
        const long j = neighbour(i, d);
        if (j < 0 || !inside(j)) continue;
        const double dj = d0 + price(i, d);
        if (dj <= max_cost && dj < cost[std::size_t(j)]) {
          if (cost[std::size_t(j)] == inf) touched.push_back(j);
          cost[std::size_t(j)] = dj;
          from[std::size_t(j)] = d ^ 1;
          heap.emplace(dj, j);
        }
      }
    }
  };
  auto node_of = [&](const Res& x) { return (x.r + 1) * PC + x.c + 1; };
  std::vector<std::vector<int>> at(std::size_t(PR * PC));
  for (int a = 0; a < int(res.size()); ++a) at[std::size_t(node_of(res[std::size_t(a)]))].push_back(a);

  // Candidates (cost, a, b), b = -1 for the edge.
  std::vector<std::tuple<double, int, int>> cand;
  for (int a = 0; a < int(res.size()); ++a) {
    const double to_edge = edge[std::size_t(node_of(res[std::size_t(a)]))];
    if (to_edge <= max_cost) cand.emplace_back(to_edge, a, -1);
    search(node_of(res[std::size_t(a)]), [&](long i, double d0) {
      for (int b : at[std::size_t(i)])
        if (b > a && res[std::size_t(b)].sign != res[std::size_t(a)].sign) cand.emplace_back(d0, a, b);
    });
  }
  std::stable_sort(cand.begin(), cand.end(), [](const auto& x, const auto& y) {
    const bool x_edge = std::get<2>(x) < 0, y_edge = std::get<2>(y) < 0;
    return std::get<0>(x) != std::get<0>(y) ? std::get<0>(x) < std::get<0>(y) : (!x_edge && y_edge);
  });
  std::vector<bool> done(res.size(), false);
  for (const auto& c : cand) {
    const int a = std::get<1>(c), b = std::get<2>(c);
    if (done[std::size_t(a)] || (b >= 0 && done[std::size_t(b)])) continue;
    done[std::size_t(a)] = true;
    long i = node_of(res[std::size_t(a)]);
    if (b >= 0) {
      done[std::size_t(b)] = true;
      search(i, [](long, double) {});
      // From b back to a along the steps search recorded.
      for (long j = node_of(res[std::size_t(b)]); j != i;) {
        const int d = from[std::size_t(j)];
        cut.cross(j / PC - 1, j % PC - 1, dr4[d], dc4[d]);
        j = neighbour(j, d);
      }
    } else {
      while (inside(i)) {
        const int d = step[std::size_t(i)];
        cut.cross(i / PC - 1, i % PC - 1, dr4[d], dc4[d]);
        i = neighbour(i, d);
      }
    }
  }
}

}  // namespace

Image unwrap_cuts(const Image& wrapped, const Mask& mask, const CutOptions& options, CutStats* stats) {
  if (!(options.weight > 0.0 && options.weight <= 1.0))
    throw std::invalid_argument("unwrap_cuts: cut weight = " + format_g(options.weight) + ": must be in (0, 1]");
  if (options.max_length < 1)
    throw std::invalid_argument("unwrap_cuts: max length = " + std::to_string(options.max_length) +
                                ": must be >= 1");
  if (!(options.max_cost > 0.0 && std::isfinite(options.max_cost)))
    throw std::invalid_argument("unwrap_cuts: max cost = " + format_g(options.max_cost) + ": must be > 0 and finite");
  if (wrapped.rows() < 1 || wrapped.cols() < 1)
    throw std::invalid_argument("unwrap_cuts: phase is " + std::to_string(wrapped.rows()) + " x " +
                                std::to_string(wrapped.cols()) + ": needs at least 1 x 1");
  if (mask.rows() != wrapped.rows() || mask.cols() != wrapped.cols())
    throw std::invalid_argument("unwrap_cuts: mask is " + std::to_string(mask.rows()) + " x " +
                                std::to_string(mask.cols()) + ", phase is " + std::to_string(wrapped.rows()) +
                                " x " + std::to_string(wrapped.cols()) + ": shapes must match");
  for (Eigen::Index i = 0; i < wrapped.size(); ++i)
    if (mask(i) && !std::isfinite(wrapped(i)))
      throw std::invalid_argument("unwrap_cuts: phase holds NaN or Inf inside the mask");
  const long R = wrapped.rows(), C = wrapped.cols();
  Image wx = Image::Zero(R, C), wy = Image::Zero(R, C);
  for (long r = 0; r < R; ++r)
    for (long c = 0; c < C; ++c) {
      if (c + 1 < C && mask(r, c) && mask(r, c + 1)) wx(r, c) = 1.0;
      if (r + 1 < R && mask(r, c) && mask(r + 1, c)) wy(r, c) = 1.0;
    }
  const Eigen::ArrayXXi q = residues(wrapped, mask);
  std::vector<Res> res;
  for (long r = 0; r < q.rows(); ++r)
    for (long c = 0; c < q.cols(); ++c)
      for (int k = 0; k < std::abs(q(r, c)); ++k) res.push_back({r, c, q(r, c) > 0 ? 1 : -1});
  Cutter cut{wx, wy, options.weight};
  if (options.cost == CutCost::length)
    cut_by_length(res, mask, q.rows(), q.cols(), options.max_length, cut);
  else
    cut_by_phase(res, wrapped, mask, q.rows(), q.cols(), options.max_cost, cut);

  CutStats local;
  CutStats& st = stats ? *stats : local;
  st.residues = int(res.size());
  st.cut_edges = cut.cut;
  return unwrap_weighted_edges(wrapped, mask, wx, wy, 1e-12, 500, &st.solve);
}

Image unwrap_cuts(const Image& wrapped, const Mask& mask, double cut_weight, CutStats* stats) {
  CutOptions o;
  o.weight = cut_weight;
  return unwrap_cuts(wrapped, mask, o, stats);
}

}  // namespace nlcwfs
