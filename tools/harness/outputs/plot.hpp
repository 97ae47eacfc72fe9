#pragma once
/// @file A small PNG line-plot writer (OpenCV, no display): several named series with a legend,
/// optional error bars (e.g. mean ± std over seeds), nice ticks, linear / symlog / categorical x.
/// The legend never hides data: it goes in a corner of the plot area that no series touches,
/// else right of the plot area (the image then wider than `width`;
/// harness/outputs/plot_legend.hpp). Same data and options give byte-identical files.

#include "harness/outputs/plot_legend.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace armsight::harness {

/// One line of the plot. Points whose x or y is NaN are skipped (the line is broken there).
struct PlotSeries {
  std::string name;       ///< legend text
  std::vector<double> x;  ///< x values (for a categorical axis: the category index 0..n-1)
  std::vector<double> y;  ///< y values, same length as x
  std::vector<double>
      spread;  ///< optional error bar half-length per point (empty: none; NaN: none there)
};

enum class XScale {
  kLinear,  ///< x as is
  kSymlog,  ///< sign(x)·log10(1 + |x|): spreads {0, 1, 2, 5, 10, 30, 90, 180} evenly-ish, keeps 0
  kCategorical,  ///< x is an index into `x_categories`, evenly spaced and labelled with those texts
};

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 900;   ///< pixels, @pre >= 200
  int height = 500;  ///< pixels, @pre >= 150
  XScale x_scale = XScale::kLinear;
  /// Logarithmic y axis (decades with 2 and 5 between): errors spanning 0.05 to 50 deg stay
  /// readable. Points (and error-bar ends) at y <= 0 are drawn at the axis' floor.
  bool y_log = false;
  std::vector<std::string> x_categories;  ///< tick labels for XScale::kCategorical
  bool legend = true;                     ///< false: no legend (one series the title names)
};

struct PlotColor {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// The colour of series `i` (a fixed palette, cycling).
PlotColor SeriesColor(int i);

/// Writes the plot as a PNG; throws std::invalid_argument for inconsistent series lengths or a
/// too small size, std::runtime_error naming the file when it cannot be written. Returns where
/// the legend went (a zero box without one).
LegendPlacement WriteLinePlot(const std::string& png_path, const std::vector<PlotSeries>& series,
                              const PlotOptions& options);

/// "Nice" tick values (1-2-5 steps) covering [lo, hi], about `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target);

}  // namespace armsight::harness
