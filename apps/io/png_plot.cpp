// Rendering of heat maps and line plots into an RGB canvas, written as PNG
// through libpng's simplified API (no setjmp / longjmp across C++ frames).
//
// Layout is computed from the font metrics: text at 2x gives 14 px capitals
// and 18 px lines; margins are sized from the widest tick label, so nothing
// is clipped whatever the number format.
#include "apps/io/png_plot.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "apps/io/atomic_file.hpp"
#include "apps/io/font5x7.hpp"

namespace nlcwfs::io {
namespace {

constexpr int kScale = 2;                             // font magnification
constexpr int kCapHeight = font::kAscent * kScale;    // 14 px
constexpr int kLineHeight = font::kHeight * kScale;   // 18 px, descenders included
constexpr int kPad = 12;                              // outer margin
constexpr int kTick = 6;                              // tick length
constexpr int kTickGap = 4;                           // tick to its label
constexpr int kLabelGap = 10;                         // tick labels to axis label
constexpr int kMaxDisplay = 1024;                     // largest heat map side, px
constexpr int kMinShortSide = 160;                    // shorter side wanted, px

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kInvalid{160, 160, 160};  // not in viridis; distinct from diverging's white
constexpr Rgb kGrid{225, 225, 225};
constexpr Rgb kLegendEdge{150, 150, 150};
constexpr Rgb kMark{230, 30, 30};  // mark lines on heat maps: apart from viridis and the grey

std::string quoted(const std::string& s) { return "'" + s + "'"; }

int text_width(const std::string& s) {
  return s.empty() ? 0 : (static_cast<int>(s.size()) * font::kAdvance - 1) * kScale;
}

class Canvas {
 public:
  Canvas(int width, int height, Rgb background)
      : width_(width), height_(height), rgb_(static_cast<size_t>(width) * height * 3) {
    clip_all();
    fill(0, 0, width, height, background);
  }
  int width() const { return width_; }
  int height() const { return height_; }
  const std::uint8_t* data() const { return rgb_.data(); }

  // Drawing outside [x0, x1) x [y0, y1) is dropped (the plot area of a line plot).
  void clip(int x0, int y0, int x1, int y1) {
    cx0_ = std::max(0, x0), cy0_ = std::max(0, y0), cx1_ = std::min(width_, x1), cy1_ = std::min(height_, y1);
  }
  void clip_all() { clip(0, 0, width_, height_); }

  void set(int x, int y, Rgb c) {
    if (x < cx0_ || x >= cx1_ || y < cy0_ || y >= cy1_) return;
    std::uint8_t* p = &rgb_[(static_cast<size_t>(y) * width_ + x) * 3];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }
  Rgb get(int x, int y) const {
    const std::uint8_t* p = &rgb_[(static_cast<size_t>(y) * width_ + x) * 3];
    return {p[0], p[1], p[2]};
  }
  void fill(int x, int y, int w, int h, Rgb c) {
    for (int j = y; j < y + h; ++j)
      for (int i = x; i < x + w; ++i) set(i, j, c);
  }
  // One-pixel outline just outside the w x h box at (x, y).
  void frame(int x, int y, int w, int h, Rgb c) {
    fill(x - 1, y - 1, w + 2, 1, c);
    fill(x - 1, y + h, w + 2, 1, c);
    fill(x - 1, y, 1, h, c);
    fill(x + w, y, 1, h, c);
  }
  // A line `thick` px wide: a square brush stepped one pixel at a time.
  void line(double x0, double y0, double x1, double y1, Rgb c, int thick) {
    const double steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1.0});
    const int n = static_cast<int>(std::ceil(steps));
    const int off = thick / 2;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))) - off;
      const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0))) - off;
      fill(x, y, thick, thick, c);
    }
  }
  void disc(double cx, double cy, double radius, Rgb c) {
    const int r = static_cast<int>(std::ceil(radius));
    const int x = static_cast<int>(std::lround(cx)), y = static_cast<int>(std::lround(cy));
    for (int j = -r; j <= r; ++j)
      for (int i = -r; i <= r; ++i)
        if (i * i + j * j <= radius * radius) set(x + i, y + j, c);
  }
  // Text with the top of its capitals at y.
  void text(int x, int y, const std::string& s, Rgb c) {
    for (size_t k = 0; k < s.size(); ++k)
      for (int row = 0; row < font::kHeight; ++row)
        for (int col = 0; col < font::kWidth; ++col)
          if (font::ink(s[k], row, col))
            fill(x + (static_cast<int>(k) * font::kAdvance + col) * kScale, y + row * kScale, kScale, kScale, c);
  }
  // Text turned 90 degrees anticlockwise (read bottom to top, as a y label),
  // starting at bottom y, with the tops of the capitals at column x.
  void text_up(int x, int y, const std::string& s, Rgb c) {
    for (size_t k = 0; k < s.size(); ++k)
      for (int row = 0; row < font::kHeight; ++row)
        for (int col = 0; col < font::kWidth; ++col)
          if (font::ink(s[k], row, col))
            fill(x + row * kScale, y - (static_cast<int>(k) * font::kAdvance + col + 1) * kScale, kScale, kScale, c);
  }
  void blit(const Canvas& src, int x, int y) {
    for (int j = 0; j < src.height(); ++j)
      for (int i = 0; i < src.width(); ++i) set(x + i, y + j, src.get(i, j));
  }

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
  int cx0_ = 0, cy0_ = 0, cx1_ = 0, cy1_ = 0;
};

void write_png(const std::string& path, const Canvas& canvas) {
  AtomicFile out(path);
  std::FILE* fp = std::fopen(out.temp_path().c_str(), "wb");
  if (!fp)
    throw std::runtime_error("cannot write " + quoted(path) + ": cannot create " + quoted(out.temp_path()) + ": " +
                             std::strerror(errno));
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(canvas.width());
  image.height = static_cast<png_uint_32>(canvas.height());
  image.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_stdio(&image, fp, 0, canvas.data(), 0, nullptr);
  const std::string message = image.message;
  png_image_free(&image);
  const bool flushed = std::fflush(fp) == 0 && !std::ferror(fp);
  const bool closed = std::fclose(fp) == 0;
  if (!ok) throw std::runtime_error("cannot write " + quoted(path) + ": libpng: " + message);
  if (!flushed || !closed) throw std::runtime_error("cannot write " + quoted(path) + ": " + std::strerror(errno));
  out.commit();
}

// ---- Colour maps: piecewise-linear between anchors spaced evenly on [0, 1].

// viridis at t = 0, 1/8, ..., 1 (its published 9-step samples).
constexpr Rgb kViridis[] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},  {49, 104, 142}, {38, 130, 142},
                            {31, 158, 137}, {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};
// A blue-white-red diverging ramp (ColorBrewer RdBu, 9 classes, reversed).
constexpr Rgb kDiverging[] = {{5, 48, 97},    {33, 102, 172}, {103, 169, 207}, {209, 229, 240}, {247, 247, 247},
                              {253, 219, 199}, {239, 138, 98}, {178, 24, 43},   {103, 0, 31}};

Rgb interpolate(const Rgb* anchors, int count, double t) {
  if (!(t > 0)) t = 0;  // NaN goes to the low end rather than reading out of range
  t = std::min(t, 1.0) * (count - 1);
  const int i = std::min(static_cast<int>(t), count - 2);
  const double f = t - i;
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (static_cast<double>(b) - a)));
  };
  return {mix(anchors[i].r, anchors[i + 1].r), mix(anchors[i].g, anchors[i + 1].g), mix(anchors[i].b, anchors[i + 1].b)};
}

// ---- Ticks.

struct Ticks {
  double step = 0;  // between values (linear axes)
  std::vector<double> values;
  std::vector<std::string> labels;
  int max_width() const {
    int w = 0;
    for (const std::string& s : labels) w = std::max(w, text_width(s));
    return w;
  }
};

// "1.5e-07" -> "1.5e-7", "2e+05" -> "2e5": shorter labels, same value.
std::string compact_exponent(std::string s) {
  const size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  const bool negative = !exponent.empty() && exponent[0] == '-';
  if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+')) exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return mantissa + "e" + (negative ? "-" : "") + exponent;
}

// Labels for values on a step of m * 10^e (m = 1, 2 or 5): fixed point with
// just the decimals the step needs, or scientific outside [1e-3, 1e5).
std::vector<std::string> format_ticks(const std::vector<double>& values, double step) {
  double largest = 0;
  for (double v : values) largest = std::max(largest, std::abs(v));
  const int e = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  const bool scientific = largest >= 1e5 || (largest > 0 && largest < 1e-3);
  std::vector<std::string> out;
  for (double v : values) {
    char text[48];
    if (std::abs(v) < step * 1e-9) {
      std::snprintf(text, sizeof text, "0");
    } else if (scientific) {
      const int digits = std::max(0, static_cast<int>(std::floor(std::log10(largest) + 1e-9)) - e);
      std::snprintf(text, sizeof text, "%.*e", digits, v);
    } else {
      std::snprintf(text, sizeof text, "%.*f", std::max(0, -e), v);
    }
    out.push_back(compact_exponent(text));
  }
  return out;
}

// About `target` (>= 3) ticks at round values (1, 2 or 5 times a power of
// ten) inside [lo, hi]. The step is the nearest round value to the range /
// target, at most 10/7 of it, so at least two ticks always fall inside.
Ticks linear_ticks(double lo, double hi, int target) {
  if (lo > hi) std::swap(lo, hi);
  target = std::max(target, 3);
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;
  const double step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * power;
  Ticks ticks;
  ticks.step = step;
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  for (double k = k0; k <= k1; ++k) ticks.values.push_back(k == 0 ? 0.0 : k * step);  // no "-0"
  ticks.labels = format_ticks(ticks.values, step);
  return ticks;
}

// Ticks for [lo, hi] drawn over `pixels`, as many as fit without labels
// touching: one per ~90 px across, ~60 px up, fewer if labels are wide.
Ticks fit_ticks(double lo, double hi, int pixels, bool horizontal) {
  const double range = std::abs(hi - lo);
  for (int target = std::max(3, pixels / (horizontal ? 90 : 60));; --target) {
    Ticks t = linear_ticks(lo, hi, target);
    const double spacing = pixels * t.step / range;
    const int need = horizontal ? t.max_width() + 12 : kCapHeight + 8;
    if (spacing >= need) return t;
    if (target > 3) continue;
    // A short axis: keep the two end ticks if they clear each other, else one.
    const size_t last = t.values.size() - 1;
    const bool both = last > 0 && pixels * (t.values[last] - t.values[0]) / range >= need;
    t.values = both ? std::vector<double>{t.values[0], t.values[last]} : std::vector<double>{t.values[0]};
    t.labels = both ? std::vector<std::string>{t.labels[0], t.labels[last]} : std::vector<std::string>{t.labels[0]};
    return t;
  }
}

// Decades 10^k covering [lo, hi] (lo > 0), thinned to about eight labels.
// `minor` gets the 2..9 multiples when few decades are shown.
Ticks log_ticks(double lo, double hi, std::vector<double>& minor) {
  const int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  const int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  const int every = std::max(1, (k1 - k0 + 7) / 8);
  Ticks ticks;
  for (int k = k0; k <= k1; ++k) {
    if ((k - k0) % every != 0) {
      minor.push_back(std::pow(10.0, k));
      continue;
    }
    ticks.values.push_back(std::pow(10.0, k));
    char text[32];
    if (k >= -2 && k <= 3)
      std::snprintf(text, sizeof text, "%.*f", std::max(0, -k), std::pow(10.0, k));
    else
      std::snprintf(text, sizeof text, "1e%d", k);
    ticks.labels.push_back(text);
  }
  if (k1 - k0 <= 6)
    for (int k = k0; k < k1; ++k)
      for (int m = 2; m <= 9; ++m) minor.push_back(m * std::pow(10.0, k));
  return ticks;
}

// ---- Heat maps.

void check_heatmap(const std::string& path, const Image& data, const Mask* valid, const HeatmapOptions& o) {
  const std::string at = "cannot plot " + quoted(path) + ": ";
  auto shape = [](Eigen::Index r, Eigen::Index c) { return "(" + std::to_string(r) + ", " + std::to_string(c) + ")"; };
  if (data.size() == 0) throw std::invalid_argument(at + "empty image " + shape(data.rows(), data.cols()));
  if (valid && valid->size() > 0 && (valid->rows() != data.rows() || valid->cols() != data.cols()))
    throw std::invalid_argument(at + "mask shape " + shape(valid->rows(), valid->cols()) + " differs from image shape " +
                                shape(data.rows(), data.cols()));
  if (o.range && !(std::isfinite(o.range->first) && std::isfinite(o.range->second) && o.range->first < o.range->second))
    throw std::invalid_argument(at + "colour range [" + std::to_string(o.range->first) + ", " +
                                std::to_string(o.range->second) + "]: must be finite with lo < hi");
  if (o.extent) {
    const Extent& e = *o.extent;
    if (!(std::isfinite(e.x0) && std::isfinite(e.x1) && std::isfinite(e.y0) && std::isfinite(e.y1)) || e.x0 == e.x1 ||
        e.y0 == e.y1)
      throw std::invalid_argument(at + "extent (" + std::to_string(e.x0) + ", " + std::to_string(e.x1) + ", " +
                                  std::to_string(e.y0) + ", " + std::to_string(e.y1) +
                                  "): must be finite with x0 != x1 and y0 != y1");
  }
  for (const std::optional<AxisTicks>* t : {&o.x_ticks, &o.y_ticks})
    if (*t && (*t)->at.size() != (*t)->labels.size())
      throw std::invalid_argument(at + std::to_string((*t)->at.size()) + " tick positions for " +
                                  std::to_string((*t)->labels.size()) + " labels: must be as many");
  if (o.min_size < 1 || o.min_size > kMaxDisplay)
    throw std::invalid_argument(at + "min_size = " + std::to_string(o.min_size) + ": must be in [1, " +
                                std::to_string(kMaxDisplay) + "]");
}

// Colour range over the valid finite samples.
std::pair<double, double> color_range(const Image& data, const Mask* valid, const HeatmapOptions& o) {
  if (o.range) return *o.range;
  double lo = INFINITY, hi = -INFINITY;
  for (Eigen::Index y = 0; y < data.rows(); ++y)
    for (Eigen::Index x = 0; x < data.cols(); ++x) {
      const double v = data(y, x);
      if (!std::isfinite(v) || (valid && valid->size() > 0 && !(*valid)(y, x))) continue;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  if (lo > hi) return {0.0, 1.0};  // nothing valid: an all-grey picture
  if (o.symmetric) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m, hi = m;
  }
  if (lo == hi) {  // a constant image: widen so the colour bar has a scale
    const double d = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= d, hi += d;
  }
  return {lo, hi};
}

// Ticks for an axis spanning [a, b] physical drawn over `pixels`: positions
// in pixels from the start of the axis (a at 0).
std::vector<double> tick_positions(const Ticks& t, double a, double b, int pixels) {
  std::vector<double> pos;
  for (double v : t.values) pos.push_back((v - a) / (b - a) * pixels);
  return pos;
}

Canvas render_heatmap(const Image& data, const Mask* valid, const PlotLabels& labels, const HeatmapOptions& o) {
  const int rows = static_cast<int>(data.rows()), cols = static_cast<int>(data.cols());
  // Display size: an integer enlargement of small images, a reduction of
  // large ones, so the longer side lands in [min_size, kMaxDisplay]; a thin
  // image is enlarged further (up to kMaxDisplay) so its short side has room
  // for ticks.
  const int longer = std::max(rows, cols), shorter = std::min(rows, cols);
  const int enlarge = std::min(std::max({1, (o.min_size + longer - 1) / longer, (kMinShortSide + shorter - 1) / shorter}),
                               std::max(1, kMaxDisplay / longer));
  const double zoom = longer > kMaxDisplay ? static_cast<double>(kMaxDisplay) / longer : enlarge;
  const int dw = std::max(1, static_cast<int>(cols * zoom)), dh = std::max(1, static_cast<int>(rows * zoom));

  const Extent ext = o.extent ? *o.extent : Extent{-0.5, cols - 0.5, -0.5, rows - 0.5};
  const auto [lo, hi] = color_range(data, valid, o);
  auto given = [](const AxisTicks& t) {
    Ticks out;
    out.values = t.at, out.labels = t.labels;
    return out;
  };
  const Ticks xt = o.x_ticks ? given(*o.x_ticks) : fit_ticks(ext.x0, ext.x1, dw, true);
  const Ticks yt = o.y_ticks ? given(*o.y_ticks) : fit_ticks(ext.y0, ext.y1, dh, false);
  const Ticks ct = fit_ticks(lo, hi, dh, false);

  // Margins from the text they hold.
  const int first_x_half = xt.labels.empty() ? 0 : text_width(xt.labels.front()) / 2;
  const int last_x_half = xt.labels.empty() ? 0 : text_width(xt.labels.back()) / 2;
  const int ylabel_w = labels.ylabel.empty() ? 0 : kLineHeight + kLabelGap;
  const int left = std::max(kPad + ylabel_w + yt.max_width() + kTickGap + kTick, kPad + first_x_half);
  const int top = kPad + (labels.title.empty() ? 0 : kLineHeight + kLabelGap) + kCapHeight / 2;
  const int bar_gap = std::max(20, last_x_half + 4), bar_w = 20;
  const int bar_x = left + dw + bar_gap;
  const int right = bar_x + bar_w + kTick + kTickGap + ct.max_width() +
                    (labels.colorbar_label.empty() ? 0 : kLabelGap + kLineHeight) + kPad;
  const int bottom = top + dh + kTick + kTickGap + kCapHeight +
                     (labels.xlabel.empty() ? 0 : kLabelGap + kLineHeight) + kPad;
  const int width = std::max(right, text_width(labels.title) + 2 * kPad);
  Canvas c(width, bottom, kWhite);

  // Image: display row 0 is the top, i.e. the last data row.
  for (int py = 0; py < dh; ++py) {
    const int y = rows - 1 - std::min(rows - 1, static_cast<int>(py / zoom));
    for (int px = 0; px < dw; ++px) {
      const int x = std::min(cols - 1, static_cast<int>(px / zoom));
      const double v = data(y, x);
      const bool ok = std::isfinite(v) && !(valid && valid->size() > 0 && !(*valid)(y, x));
      c.set(left + px, top + py, ok ? colormap_rgb(o.colormap, (v - lo) / (hi - lo)) : kInvalid);
    }
  }
  c.frame(left, top, dw, dh, kInk);
  for (const MarkLine& m : o.marks) {
    const double t = m.vertical ? (m.at - ext.x0) / (ext.x1 - ext.x0) : (m.at - ext.y0) / (ext.y1 - ext.y0);
    if (!(t >= 0 && t <= 1)) continue;
    if (m.vertical) {
      const int x = left + static_cast<int>(std::lround(std::clamp(t * dw, 0.0, dw - 1.0)));
      c.fill(x - 1, top, 2, dh, kMark);
      c.text(std::min(x + 4, left + dw - text_width(m.label) - 2), top + 4, m.label, kMark);
    } else {
      const int y = top + dh - 1 - static_cast<int>(std::lround(std::clamp(t * dh, 0.0, dh - 1.0)));
      c.fill(left, y - 1, dw, 2, kMark);
      c.text(left + 4, std::max(top + 2, y - 4 - kCapHeight), m.label, kMark);
    }
  }

  // Axes: x ticks below, y ticks to the left (y0 at the bottom).
  const std::vector<double> xp = tick_positions(xt, ext.x0, ext.x1, dw);
  for (size_t i = 0; i < xp.size(); ++i) {
    const int x = left + static_cast<int>(std::lround(std::clamp(xp[i], 0.0, dw - 1.0)));
    c.fill(x, top + dh + 1, 1, kTick, kInk);
    c.text(x - text_width(xt.labels[i]) / 2, top + dh + 1 + kTick + kTickGap, xt.labels[i], kInk);
  }
  const std::vector<double> yp = tick_positions(yt, ext.y0, ext.y1, dh);
  for (size_t i = 0; i < yp.size(); ++i) {
    const int y = top + dh - 1 - static_cast<int>(std::lround(std::clamp(yp[i], 0.0, dh - 1.0)));
    c.fill(left - 1 - kTick, y, kTick, 1, kInk);
    c.text(left - 1 - kTick - kTickGap - text_width(yt.labels[i]), y - kCapHeight / 2, yt.labels[i], kInk);
  }

  // Colour bar: hi at the top.
  for (int py = 0; py < dh; ++py) {
    const Rgb col = colormap_rgb(o.colormap, 1.0 - (py + 0.5) / dh);
    c.fill(bar_x, top + py, bar_w, 1, col);
  }
  c.frame(bar_x, top, bar_w, dh, kInk);
  const std::vector<double> cp = tick_positions(ct, lo, hi, dh);
  for (size_t i = 0; i < cp.size(); ++i) {
    const int y = top + dh - 1 - static_cast<int>(std::lround(std::clamp(cp[i], 0.0, dh - 1.0)));
    c.fill(bar_x + bar_w + 1, y, kTick, 1, kInk);
    c.text(bar_x + bar_w + 1 + kTick + kTickGap, y - kCapHeight / 2, ct.labels[i], kInk);
  }

  // Labels.
  const int title_x = std::clamp(left + dw / 2 - text_width(labels.title) / 2, kPad, width - kPad - text_width(labels.title));
  c.text(title_x, kPad, labels.title, kInk);
  c.text(left + dw / 2 - text_width(labels.xlabel) / 2, bottom - kPad - kLineHeight + 2, labels.xlabel, kInk);
  c.text_up(kPad, top + dh / 2 + text_width(labels.ylabel) / 2, labels.ylabel, kInk);
  c.text_up(right - kPad - kLineHeight, top + dh / 2 + text_width(labels.colorbar_label) / 2, labels.colorbar_label,
            kInk);
  return c;
}

// ---- Line plots.

constexpr Rgb kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},   {214, 39, 40},
                            {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127}};

}  // namespace

Rgb colormap_rgb(Colormap map, double t) {
  return map == Colormap::viridis ? interpolate(kViridis, 9, t) : interpolate(kDiverging, 9, t);
}

void heatmap(const std::string& path, const Image& data, const Mask* valid, const PlotLabels& labels,
             const HeatmapOptions& options) {
  check_heatmap(path, data, valid, options);
  write_png(path, render_heatmap(data, valid, labels, options));
}

void heatmap_panel(const std::string& path, const std::vector<HeatmapPanel>& panels, const std::string& title,
                   int columns) {
  if (panels.empty()) throw std::invalid_argument("cannot plot " + quoted(path) + ": no panels given");
  if (columns < 0)
    throw std::invalid_argument("cannot plot " + quoted(path) + ": columns = " + std::to_string(columns) +
                                ": must be >= 0 (0: one row)");
  for (const HeatmapPanel& p : panels) check_heatmap(path, p.data, &p.valid, p.options);
  std::vector<Canvas> cells;
  int cell_w = 0, cell_h = 0;
  for (const HeatmapPanel& p : panels) {
    cells.push_back(render_heatmap(p.data, &p.valid, p.labels, p.options));
    cell_w = std::max(cell_w, cells.back().width());
    cell_h = std::max(cell_h, cells.back().height());
  }
  const int n = static_cast<int>(cells.size());
  const int ncol = columns == 0 ? n : std::min(columns, n);
  const int nrow = (n + ncol - 1) / ncol;
  const int head = title.empty() ? 0 : kPad + kLineHeight;
  Canvas c(std::max(ncol * cell_w, text_width(title) + 2 * kPad), head + nrow * cell_h, kWhite);
  c.text(c.width() / 2 - text_width(title) / 2, kPad, title, kInk);
  for (int i = 0; i < n; ++i)  // left-aligned, so the image columns line up
    c.blit(cells[i], (i % ncol) * cell_w, head + (i / ncol) * cell_h);
  write_png(path, c);
}

void line_plot(const std::string& path, const std::vector<Series>& series, const PlotLabels& labels,
               const LinePlotOptions& o) {
  const std::string at = "cannot plot " + quoted(path) + ": ";
  if (series.empty()) throw std::invalid_argument(at + "no series given");
  if (o.width < 200 || o.height < 150 || o.width > 8192 || o.height > 8192)
    throw std::invalid_argument(at + "size " + std::to_string(o.width) + " x " + std::to_string(o.height) +
                                ": must be within 200 x 150 to 8192 x 8192");
  auto drawable = [&](double x, double y) { return std::isfinite(x) && std::isfinite(y) && (!o.log_y || y > 0); };
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  for (const Series& s : series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument(at + "series " + quoted(s.name) + ": x has " + std::to_string(s.x.size()) +
                                  " values, y has " + std::to_string(s.y.size()) + "; they must match");
    for (size_t i = 0; i < s.x.size(); ++i)
      if (drawable(s.x[i], s.y[i])) {
        xlo = std::min(xlo, s.x[i]), xhi = std::max(xhi, s.x[i]);
        ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
      }
  }
  if (xlo > xhi)
    throw std::invalid_argument(at + (o.log_y ? "no point with finite x and finite y > 0 (log y axis)"
                                              : "no point with finite x and y"));
  if (xlo == xhi) xlo -= 0.5, xhi += 0.5;

  // y axis: whole decades on a log axis; 5% headroom on a linear one.
  std::vector<double> minor;
  Ticks yt;
  if (o.log_y) {
    if (ylo == yhi) ylo /= 10, yhi *= 10;
    yt = log_ticks(ylo, yhi, minor);
    ylo = std::pow(10.0, std::floor(std::log10(ylo) + 1e-9));
    yhi = std::pow(10.0, std::ceil(std::log10(yhi) - 1e-9));
  } else {
    if (ylo == yhi) {
      const double d = ylo == 0 ? 1.0 : std::abs(ylo) * 0.1;
      ylo -= d, yhi += d;
    }
    const double margin = 0.05 * (yhi - ylo);
    ylo -= margin, yhi += margin;
    yt = fit_ticks(ylo, yhi, o.height - 120, false);  // about the plot height; margins come later
  }
  const Ticks xt = fit_ticks(xlo, xhi, o.width - 160, true);

  const int left = kPad + (labels.ylabel.empty() ? 0 : kLineHeight + kLabelGap) + yt.max_width() + kTickGap + kTick;
  const int top = kPad + (labels.title.empty() ? 0 : kLineHeight + kLabelGap) + kCapHeight / 2;
  const int right = o.width - kPad - (xt.labels.empty() ? 0 : text_width(xt.labels.back()) / 2);
  const int bottom = o.height - kPad - (labels.xlabel.empty() ? 0 : kLineHeight + kLabelGap) - kCapHeight -
                     kTickGap - kTick;
  const int pw = right - left, ph = bottom - top;
  if (pw < 50 || ph < 50)
    throw std::invalid_argument(at + "size " + std::to_string(o.width) + " x " + std::to_string(o.height) +
                                " leaves no room for the plot area after the labels");
  auto to_px = [&](double x) { return left + (x - xlo) / (xhi - xlo) * (pw - 1); };
  auto to_py = [&](double y) {
    const double t = o.log_y ? (std::log10(y) - std::log10(ylo)) / (std::log10(yhi) - std::log10(ylo))
                             : (y - ylo) / (yhi - ylo);
    return top + (1.0 - t) * (ph - 1);
  };

  Canvas c(o.width, o.height, kWhite);
  // Grid and ticks.
  for (size_t i = 0; i < xt.values.size(); ++i) {
    const int x = static_cast<int>(std::lround(to_px(xt.values[i])));
    c.fill(x, top, 1, ph, kGrid);
    c.fill(x, bottom + 1, 1, kTick, kInk);
    c.text(x - text_width(xt.labels[i]) / 2, bottom + 1 + kTick + kTickGap, xt.labels[i], kInk);
  }
  for (double v : minor) {
    if (v < ylo || v > yhi) continue;
    c.fill(left - 1 - kTick / 2, static_cast<int>(std::lround(to_py(v))), kTick / 2, 1, kInk);
  }
  for (size_t i = 0; i < yt.values.size(); ++i) {
    const int y = static_cast<int>(std::lround(to_py(yt.values[i])));
    c.fill(left, y, pw, 1, kGrid);
    c.fill(left - 1 - kTick, y, kTick, 1, kInk);
    c.text(left - 1 - kTick - kTickGap - text_width(yt.labels[i]), y - kCapHeight / 2, yt.labels[i], kInk);
  }
  c.frame(left, top, pw, ph, kInk);

  // Series: lines between consecutive drawable points, markers if sparse.
  c.clip(left, top, right, bottom);
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    const Rgb col = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    const bool markers = s.x.size() <= 60;
    bool have_prev = false;
    double px0 = 0, py0 = 0;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i])) {
        have_prev = false;
        continue;
      }
      const double px = to_px(s.x[i]), py = to_py(s.y[i]);
      if (have_prev) c.line(px0, py0, px, py, col, 2);
      if (markers) c.disc(px, py, 3.0, col);
      px0 = px, py0 = py, have_prev = true;
    }
  }
  c.clip_all();

  // Legend in the top-right corner of the plot area.
  int legend_w = 0, entries = 0;
  for (const Series& s : series)
    if (!s.name.empty()) legend_w = std::max(legend_w, text_width(s.name)), ++entries;
  if (entries > 0) {
    const int row_h = kLineHeight + 4, sample = 28;
    const int box_w = 8 + sample + 8 + legend_w + 8, box_h = 6 + entries * row_h + 2;
    const int bx = right - box_w - 8, by = top + 8;
    c.fill(bx, by, box_w, box_h, kWhite);
    c.frame(bx, by, box_w, box_h, kLegendEdge);
    int row = 0;
    for (size_t k = 0; k < series.size(); ++k) {
      if (series[k].name.empty()) continue;
      const Rgb col = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
      const int y = by + 6 + row * row_h;
      c.line(bx + 8, y + kCapHeight / 2, bx + 8 + sample, y + kCapHeight / 2, col, 2);
      c.disc(bx + 8 + sample / 2.0, y + kCapHeight / 2, 3.0, col);
      c.text(bx + 8 + sample + 8, y, series[k].name, kInk);
      ++row;
    }
  }

  // Labels.
  c.text(left + pw / 2 - text_width(labels.title) / 2, kPad, labels.title, kInk);
  c.text(left + pw / 2 - text_width(labels.xlabel) / 2, o.height - kPad - kLineHeight + 2, labels.xlabel, kInk);
  c.text_up(kPad, top + ph / 2 + text_width(labels.ylabel) / 2, labels.ylabel, kInk);
  write_png(path, c);
}

}  // namespace nlcwfs::io
