#include "harness/outputs/plot.hpp"
#include "harness/outputs/plot_legend.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace armsight::harness {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickFont = 0.42;
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(230, 230, 230);

cv::Scalar Bgr(const PlotColor& c) { return cv::Scalar(c.b, c.g, c.r); }

double Symlog(double x) { return std::copysign(std::log10(1.0 + std::abs(x)), x); }

double TransformX(double x, XScale scale) { return scale == XScale::kSymlog ? Symlog(x) : x; }

/// Decimals enough for the step: 0.025 needs 3.
int StepDecimals(double step) {
  int decimals = 0;
  while (step > 0 && decimals < 6) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
    ++decimals;
  }
  return decimals;
}

std::string FormatTick(double v, double step) {
  char buf[64];
  if (std::abs(v) < step * 1e-9) v = 0;
  const int decimals = StepDecimals(step);
  if (std::abs(v) >= 1e6 || (std::abs(v) > 0 && std::abs(v) < 1e-4)) {
    std::snprintf(buf, sizeof(buf), "%.3g", v);
  } else {
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  }
  return buf;
}

/// Symlog ticks: 0 and ±{1, 2, 5}·10^k inside [lo, hi] (only the powers of ten when that is too
/// many).
std::vector<double> SymlogTicks(double lo, double hi) {
  std::vector<double> all, decades;
  if (lo <= 0 && hi >= 0) {
    all.push_back(0);
    decades.push_back(0);
  }
  for (int sign : {-1, 1}) {
    for (int k = -3; k <= 9; ++k) {
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = sign * m * std::pow(10.0, k);
        if (v < lo || v > hi) continue;
        if (std::abs(v) < 1 && lo <= 0 && hi >= 1)
          continue;  // no 0.x ticks when the range spans decades
        all.push_back(v);
        if (m == 1.0) decades.push_back(v);
      }
    }
  }
  std::vector<double>& ticks = all.size() > 12 ? decades : all;
  std::sort(ticks.begin(), ticks.end());
  return ticks;
}

void PutText(cv::Mat& img, const std::string& text, cv::Point at, double scale, int thickness = 1) {
  cv::putText(img, text, at, kFont, scale, kBlack, thickness, cv::LINE_AA);
}

cv::Size TextSize(const std::string& text, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline);
}

}  // namespace

PlotColor SeriesColor(int i) {
  // Tableau 10.
  static const PlotColor kPalette[] = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  return kPalette[((i % 10) + 10) % 10];
}

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!(hi > lo) || target < 1) return {lo};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

namespace {

void CheckPlotInput(const std::string& png_path, const std::vector<PlotSeries>& series,
                    const PlotOptions& o) {
  if (o.width < 200 || o.height < 150) {
    throw std::invalid_argument("plot " + png_path + ": expected a size of at least 200x150, got " +
                                std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  for (const auto& s : series) {
    if (s.x.size() != s.y.size() || (!s.spread.empty() && s.spread.size() != s.y.size())) {
      throw std::invalid_argument("plot " + png_path + ": series '" + s.name +
                                  "': expected x, y (and spread) of equal length, got " +
                                  std::to_string(s.x.size()) + ", " + std::to_string(s.y.size()) +
                                  (s.spread.empty() ? "" : ", " + std::to_string(s.spread.size())));
    }
  }
}

/// y in plot coordinates: log10 of y for a log axis (y at least half the smallest positive y).
struct YTransform {
  bool log = false;
  double floor_y = 1;  ///< smallest positive y of the data
  double operator()(double y) const { return log ? std::log10(std::max(y, floor_y * 0.5)) : y; }
};

/// The data's ranges over the valid points, in plot coordinates for y.
struct DataRange {
  double x_lo, x_hi, y_lo, y_hi;
};

YTransform MakeYTransform(const std::vector<PlotSeries>& series, const PlotOptions& o) {
  const double inf = std::numeric_limits<double>::infinity();
  double floor_y = inf;
  for (const auto& s : series) {
    for (size_t i = 0; i < s.y.size(); ++i) {
      if (std::isfinite(s.y[i]) && s.y[i] > 0) floor_y = std::min(floor_y, s.y[i]);
    }
  }
  if (!std::isfinite(floor_y)) floor_y = 1;
  return {o.y_log, floor_y};
}

DataRange MeasureData(const std::vector<PlotSeries>& series, const PlotOptions& o,
                      const YTransform& ty) {
  const double inf = std::numeric_limits<double>::infinity();
  double x_lo = inf, x_hi = -inf, y_lo = inf, y_hi = -inf;
  for (const auto& s : series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double e =
          !s.spread.empty() && std::isfinite(s.spread[i]) ? std::abs(s.spread[i]) : 0.0;
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, ty(s.y[i] - e));
      y_hi = std::max(y_hi, ty(s.y[i] + e));
    }
  }
  if (o.x_scale == XScale::kCategorical) {
    x_lo = 0;
    x_hi = std::max<double>(0, static_cast<double>(o.x_categories.size()) - 1);
  }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1;
  if (!std::isfinite(y_lo)) y_lo = 0, y_hi = 1;
  if (y_hi - y_lo < 1e-12) {
    const double pad = std::max(1e-6, 0.1 * std::abs(y_lo));
    y_lo -= pad, y_hi += pad;
  }
  return {x_lo, x_hi, y_lo, y_hi};
}

/// An axis in plot coordinates: its extent and its ticks (position, label).
struct Axis {
  double lo = 0, hi = 1;
  std::vector<std::pair<double, std::string>> ticks;
  std::string label;
};

/// The y axis from the data's y range: decades (1-2-5 within few) on a log axis, else nice ticks
/// with the range widened to whole steps.
Axis MakeYAxis(double y_lo, double y_hi, const PlotOptions& o) {
  Axis a;
  a.label = o.y_label;
  if (o.y_log) {
    y_lo = std::floor(y_lo + 1e-9);
    y_hi = std::ceil(y_hi - 1e-9);
    if (y_hi <= y_lo) y_hi = y_lo + 1;
    for (int d = static_cast<int>(y_lo); d <= static_cast<int>(y_hi); ++d) {
      for (double m : {1.0, 2.0, 5.0}) {
        const double u = d + std::log10(m);
        if (u < y_lo - 1e-9 || u > y_hi + 1e-9 || (m != 1.0 && y_hi - y_lo > 4)) continue;
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%g", m * std::pow(10.0, d));
        a.ticks.emplace_back(u, buf);
      }
    }
  } else {
    std::vector<double> ticks = NiceTicks(y_lo, y_hi, 6);
    const double y_step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    y_lo = std::min(y_lo, std::floor(y_lo / y_step + 1e-9) * y_step);
    y_hi = std::max(y_hi, std::ceil(y_hi / y_step - 1e-9) * y_step);
    for (double v : NiceTicks(y_lo, y_hi, 6)) a.ticks.emplace_back(v, FormatTick(v, y_step));
  }
  a.lo = y_lo;
  a.hi = y_hi;
  return a;
}

/// The x axis in plot coordinates (after the transform), padded a little: categories, symlog
/// ticks (the data's own x values when there are few), or nice linear ticks.
Axis MakeXAxis(const std::vector<PlotSeries>& series, const PlotOptions& o, double x_lo,
               double x_hi) {
  Axis a;
  a.label = o.x_label;
  a.lo = TransformX(x_lo, o.x_scale), a.hi = TransformX(x_hi, o.x_scale);
  if (o.x_scale == XScale::kCategorical) {
    a.lo -= 0.5, a.hi += 0.5;
  } else {
    if (a.hi - a.lo < 1e-12) a.lo -= 1, a.hi += 1;
    const double pad = 0.03 * (a.hi - a.lo);
    a.lo -= pad, a.hi += pad;
  }
  if (o.x_scale == XScale::kCategorical) {
    for (size_t i = 0; i < o.x_categories.size(); ++i)
      a.ticks.emplace_back(static_cast<double>(i), o.x_categories[i]);
  } else if (o.x_scale == XScale::kSymlog) {
    // The data's own x values when there are few (speeds 0, 1, 2, 5, 10, 30, 90, 180), else 1-2-5.
    std::vector<double> xs;
    for (const auto& s : series) {
      for (size_t i = 0; i < s.x.size(); ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) xs.push_back(s.x[i]);
      }
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    if (xs.size() > 12 || xs.size() < 2) xs = SymlogTicks(x_lo, x_hi);
    for (double v : xs) {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%g", v);
      a.ticks.emplace_back(Symlog(v), buf);
    }
  } else {
    const auto t = NiceTicks(x_lo, x_hi, 8);
    const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
    // Large values in small steps (absolute time stamps: 1.3e9 s in 2 s steps) are labelled
    // from a round base that the axis label names, as "x [s] (+1305031100)".
    double x_base = 0;  // the linear ticks' labels are v - x_base
    if (!t.empty() && std::max(std::abs(t.front()), std::abs(t.back())) >= 1e5 * step) {
      x_base = std::floor(t.front() / (10 * step)) * 10 * step;
    }
    for (double v : t) a.ticks.emplace_back(v, FormatTick(v - x_base, step));
    if (x_base != 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (+%.*f)", StepDecimals(10 * step), x_base);
      a.label += buf;
    }
  }
  return a;
}

/// Where the plot area sits in the image, and plot coordinates to pixels.
struct Frame {
  cv::Rect area;
  bool vertical_x = false;  ///< category labels written vertically (they would overlap)
  double u_lo, u_hi, y_lo, y_hi;
  int px(double u) const {
    return area.x + static_cast<int>(std::lround((u - u_lo) / (u_hi - u_lo) * area.width));
  }
  int py(double y) const {
    return area.y + area.height -
           static_cast<int>(std::lround((y - y_lo) / (y_hi - y_lo) * area.height));
  }
};

Frame LayOut(const Axis& x, const Axis& y, const PlotOptions& o) {
  int y_label_w = 0;
  for (const auto& t : y.ticks)
    y_label_w = std::max(y_label_w, TextSize(t.second, kTickFont).width);
  // Categories whose labels would overlap are written vertically, below the axis.
  int x_label_w = 0;
  for (const auto& t : x.ticks)
    x_label_w = std::max(x_label_w, TextSize(t.second, kTickFont).width);
  const int left = 22 + y_label_w + 10, right = 20, top = o.title.empty() ? 20 : 44;
  const double spacing = x.ticks.size() > 1 ? static_cast<double>(o.width - left - right) /
                                                  static_cast<double>(x.ticks.size())
                                            : 1e9;
  const bool vertical_x = o.x_scale == XScale::kCategorical && x_label_w + 6 > spacing;
  const int bottom = vertical_x ? std::min(o.height / 2, 40 + x_label_w) : 56;
  return {cv::Rect(left, top, o.width - left - right, o.height - top - bottom),
          vertical_x,
          x.lo,
          x.hi,
          y.lo,
          y.hi};
}

/// Grid, ticks, tick labels, the frame, the title and the axis labels.
void DrawAxes(cv::Mat& img, const Frame& f, const Axis& x, const Axis& y, const PlotOptions& o) {
  const cv::Rect& area = f.area;
  for (const auto& [v, label] : y.ticks) {
    const int py = f.py(v);
    cv::line(img, {area.x, py}, {area.x + area.width, py}, kGrid, 1, cv::LINE_8);
    const cv::Size sz = TextSize(label, kTickFont);
    PutText(img, label, {area.x - 6 - sz.width, py + sz.height / 2}, kTickFont);
  }
  for (const auto& [u, label] : x.ticks) {
    const int px = f.px(u);
    cv::line(img, {px, area.y}, {px, area.y + area.height}, kGrid, 1, cv::LINE_8);
    const cv::Size sz = TextSize(label, kTickFont);
    if (f.vertical_x) {
      // Written horizontally into its own image and turned: reads bottom to top, ends at the axis.
      cv::Mat text(sz.height + 6, sz.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
      PutText(text, label, {2, sz.height + 1}, kTickFont);
      cv::Mat turned;
      cv::rotate(text, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
      const int x0 = std::clamp(px - turned.cols / 2, 0, o.width - turned.cols);
      const int y0 = area.y + area.height + 6;
      const int rows = std::min(turned.rows, o.height - y0);
      if (rows > 0)
        turned(cv::Rect(0, 0, turned.cols, rows)).copyTo(img(cv::Rect(x0, y0, turned.cols, rows)));
    } else {
      PutText(img, label, {px - sz.width / 2, area.y + area.height + 8 + sz.height}, kTickFont);
    }
  }
  cv::rectangle(img, area, kBlack, 1, cv::LINE_8);
  if (!o.title.empty()) {
    const cv::Size sz = TextSize(o.title, 0.6, 1);
    PutText(img, o.title, {(o.width - sz.width) / 2, 28}, 0.6, 1);
  }
  if (!x.label.empty() && !f.vertical_x) {  // vertical category labels speak for themselves
    const cv::Size sz = TextSize(x.label, 0.5);
    PutText(img, x.label, {area.x + (area.width - sz.width) / 2, o.height - 10}, 0.5);
  }
  if (!y.label.empty()) {
    const cv::Size sz = TextSize(y.label, 0.5);
    cv::Mat text(sz.height + 8, sz.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
    PutText(text, y.label, {2, sz.height + 2}, 0.5);
    cv::Mat rotated;
    cv::rotate(text, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = std::max(0, area.y + (area.height - rotated.rows) / 2);
    const cv::Rect dst(4, y0, rotated.cols, std::min(rotated.rows, o.height - y0));
    rotated(cv::Rect(0, 0, dst.width, dst.height)).copyTo(img(dst));
  }
}

/// The series, clipped to the plot area: lines between valid points (not for categories), error
/// bars and markers. Returns what they drew, in image pixels, for the legend.
std::vector<PixelSegment> DrawSeries(cv::Mat& img, const Frame& f,
                                     const std::vector<PlotSeries>& series, const PlotOptions& o,
                                     const YTransform& ty) {
  cv::Mat plot = img(f.area);
  const cv::Point origin(f.area.x, f.area.y);
  std::vector<PixelSegment> drawn;
  const auto keep = [&](cv::Point a, cv::Point b, double radius) {
    drawn.push_back({double(a.x + origin.x), double(a.y + origin.y), double(b.x + origin.x),
                     double(b.y + origin.y), radius});
  };
  constexpr int kMarker = 4;
  for (size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const cv::Scalar c = Bgr(SeriesColor(static_cast<int>(k)));
    std::vector<cv::Point> run;
    const auto flush = [&] {
      // Categories are not a continuum: points and error bars only.
      if (run.size() > 1 && o.x_scale != XScale::kCategorical) {
        cv::polylines(plot, run, false, c, 2, cv::LINE_AA);
        for (size_t i = 1; i < run.size(); ++i) keep(run[i - 1], run[i], 1.5);
      }
      run.clear();
    };
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      run.push_back(cv::Point(f.px(TransformX(s.x[i], o.x_scale)), f.py(ty(s.y[i]))) - origin);
    }
    flush();
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const cv::Point p = cv::Point(f.px(TransformX(s.x[i], o.x_scale)), f.py(ty(s.y[i]))) - origin;
      if (!s.spread.empty() && std::isfinite(s.spread[i]) && s.spread[i] != 0) {
        const int y0 = f.py(ty(s.y[i] - std::abs(s.spread[i]))) - origin.y;
        const int y1 = f.py(ty(s.y[i] + std::abs(s.spread[i]))) - origin.y;
        cv::line(plot, {p.x, y0}, {p.x, y1}, c, 1, cv::LINE_8);
        cv::line(plot, {p.x - 4, y0}, {p.x + 4, y0}, c, 1, cv::LINE_8);
        cv::line(plot, {p.x - 4, y1}, {p.x + 4, y1}, c, 1, cv::LINE_8);
        keep({p.x, y0}, {p.x, y1}, 0.5);
        keep({p.x - 4, y0}, {p.x + 4, y0}, 0.5);
        keep({p.x - 4, y1}, {p.x + 4, y1}, 0.5);
      }
      cv::circle(plot, p, kMarker, c, cv::FILLED, cv::LINE_8);
      keep(p, p, kMarker);
    }
  }
  return drawn;
}

/// The legend: in a corner of the plot area that hides no data, else right of it (the image
/// widened for it).
LegendPlacement DrawLegend(cv::Mat& img, const std::vector<PixelSegment>& drawn, const Frame& f,
                           const std::vector<PlotSeries>& series, const PlotOptions& o) {
  LegendPlacement legend;
  if (series.empty() || !o.legend) return legend;
  int text_w = 0;
  for (const auto& s : series) text_w = std::max(text_w, TextSize(s.name, kTickFont).width);
  const int row_h = 18, w = text_w + 44, h = row_h * static_cast<int>(series.size()) + 8;
  legend = PlaceLegend(drawn, {f.area.x, f.area.y, f.area.width, f.area.height}, w, h);
  if (legend.outside) {
    cv::Mat wide(std::max(o.height, legend.box.y + h + 8), legend.box.x + w + 8, CV_8UC3,
                 cv::Scalar(255, 255, 255));
    img.copyTo(wide(cv::Rect(0, 0, img.cols, img.rows)));
    img = wide;
  }
  const cv::Rect box(legend.box.x, legend.box.y, w, h);
  cv::rectangle(img, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, box, cv::Scalar(160, 160, 160), 1, cv::LINE_8);
  for (size_t k = 0; k < series.size(); ++k) {
    const int y = box.y + 4 + row_h * static_cast<int>(k) + row_h / 2;
    const cv::Scalar c = Bgr(SeriesColor(static_cast<int>(k)));
    cv::line(img, {box.x + 6, y}, {box.x + 30, y}, c, 2, cv::LINE_8);
    cv::circle(img, {box.x + 18, y}, 4, c, cv::FILLED, cv::LINE_8);
    PutText(img, series[k].name, {box.x + 36, y + 5}, kTickFont);
  }
  return legend;
}

void WritePng(const cv::Mat& img, const std::string& png_path) {
  std::vector<unsigned char> png;
  cv::imencode(".png", img, png);
  std::ofstream out(png_path, std::ios::binary | std::ios::trunc);
  if (out)
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!out) throw std::runtime_error("cannot write plot " + png_path);
}

}  // namespace

LegendPlacement WriteLinePlot(const std::string& png_path, const std::vector<PlotSeries>& series,
                              const PlotOptions& o) {
  CheckPlotInput(png_path, series, o);
  const YTransform ty = MakeYTransform(series, o);
  const DataRange data = MeasureData(series, o, ty);
  const Axis y = MakeYAxis(data.y_lo, data.y_hi, o);
  const Axis x = MakeXAxis(series, o, data.x_lo, data.x_hi);
  const Frame frame = LayOut(x, y, o);
  cv::Mat img(o.height, o.width, CV_8UC3, cv::Scalar(255, 255, 255));
  DrawAxes(img, frame, x, y, o);
  const std::vector<PixelSegment> drawn = DrawSeries(img, frame, series, o, ty);
  const LegendPlacement legend = DrawLegend(img, drawn, frame, series, o);
  WritePng(img, png_path);
  return legend;
}

}  // namespace armsight::harness
