// PNG pictures for people: heat maps with a colour bar, panels of heat maps,
// and line plots (convergence curves). Self-contained: libpng writes the file,
// text comes from the embedded bitmap font (font5x7.hpp) at 2x, colour maps
// are interpolated between a few anchor colours.
//
// Heat maps follow the physical picture: row 0 of the image is drawn at the
// bottom and y grows upwards (like origin='lower'), column 0 on the left.
// Small images are enlarged by nearest neighbour (every sample stays a crisp
// block), large ones reduced the same way to at most 1024 px.
// Every file is written through AtomicFile: no half-written PNG is left.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/field.hpp"

namespace nlcwfs::io {

struct PlotLabels {
  std::string title, xlabel, ylabel;
  std::string colorbar_label;  // heat maps only
};

// Physical coordinates of the image edges, for the tick labels: x0 is the
// left edge of column 0 and x1 the right edge of the last column; y0 the
// bottom edge of row 0 and y1 the top edge of the last row (as matplotlib's
// extent). Grid::coord pixel centres: x0 = -(N/2 + 0.5) dx, x1 = (N/2 - 0.5) dx.
struct Extent {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

// viridis: dark blue to yellow, for intensities and phases. diverging: blue,
// white at the middle, red; for residuals (use with symmetric = true).
enum class Colormap { viridis, diverging };

// Ticks placed by the caller (the cells of a map on a log grid, say): at
// positions in extent coordinates, each with its label.
struct AxisTicks {
  std::vector<double> at;
  std::vector<std::string> labels;
};

// A straight line across the image at `at` (extent coordinates), vertical
// (an x value) or horizontal, drawn in red with its label inside the image.
struct MarkLine {
  bool vertical = true;
  double at = 0;
  std::string label;
};

struct HeatmapOptions {
  std::optional<Extent> extent;  // none: pixel indices (centres at 0, 1, ...)
  std::optional<AxisTicks> x_ticks, y_ticks;  // none: evenly spaced ticks of the extent
  std::vector<MarkLine> marks;                // outside the extent: not drawn
  Colormap colormap = Colormap::viridis;
  bool symmetric = false;                         // range [-m, m], m = max |value|
  std::optional<std::pair<double, double>> range;  // fixed [lo, hi]; overrides symmetric
  int min_size = 384;  // enlarge so the longer side is at least this many px
};

// One heat map with title, labelled axes and a colour bar. Samples where
// `valid` is false (nullptr: all valid) or that are not finite are drawn in
// a neutral grey and left out of the colour range. Throws
// std::invalid_argument for an empty image, a mask of another shape, a bad
// range or extent; std::runtime_error if the file cannot be written.
void heatmap(const std::string& path, const Image& data, const Mask* valid, const PlotLabels& labels,
             const HeatmapOptions& options = {});

struct HeatmapPanel {
  Image data;
  Mask valid;  // empty: all valid
  PlotLabels labels;
  HeatmapOptions options;
};

// Several heat maps in a grid, each with its own title and colour bar, under
// an optional overall title. `columns` = 0 puts them all in one row.
void heatmap_panel(const std::string& path, const std::vector<HeatmapPanel>& panels, const std::string& title = "",
                   int columns = 0);

struct Series {
  std::string name;  // legend entry; empty: not in the legend
  std::vector<double> x, y;
};

struct LinePlotOptions {
  bool log_y = false;  // points with y <= 0 cannot be drawn and break the line
  int width = 800, height = 500;
};

// Lines (with point markers when there are few points) on linear x and
// linear or log y axes, with ticks, grid and a legend. Non-finite points
// break the line. Throws std::invalid_argument for no series, x and y of
// different lengths, or nothing drawable.
void line_plot(const std::string& path, const std::vector<Series>& series, const PlotLabels& labels,
               const LinePlotOptions& options = {});

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// The colour map at t in [0, 1] (clamped).
Rgb colormap_rgb(Colormap map, double t);

}  // namespace nlcwfs::io
