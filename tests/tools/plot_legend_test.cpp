// Where a plot's legend goes (harness/outputs/plot_legend.hpp): a free inside corner of the plot
// area, else outside it; and in the drawn PNG no series pixel under the legend.
#include "harness/outputs/plot.hpp"
#include "harness/outputs/plot_legend.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <random>

namespace armsight::harness {
namespace {

const PixelRect kArea{100, 50, 600, 400};  // x 100..699, y 50..449

bool Same(const PixelRect& a, const PixelRect& b) {
  return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}

TEST(PlotLegend, SegmentTouchesRectAllowsForWidthAndAntialiasing) {
  const PixelRect r{10, 10, 20, 10};                        // pixels 10..29 x 10..19
  EXPECT_TRUE(SegmentTouchesRect({0, 15, 40, 15, 0}, r));   // straight through
  EXPECT_TRUE(SegmentTouchesRect({15, 12, 15, 12, 0}, r));  // a point inside
  EXPECT_TRUE(SegmentTouchesRect({0, 0, 40, 30, 0}, r));    // diagonal through
  EXPECT_FALSE(SegmentTouchesRect({0, 0, 40, 0, 0}, r));    // 10 px above
  EXPECT_FALSE(SegmentTouchesRect({0, 7, 40, 7, 1}, r));    // 3 px above, 1 px wide + 1 px: clear
  EXPECT_TRUE(SegmentTouchesRect({0, 7, 40, 7, 2}, r));     // 2 px wide + 1 px: reaches row 10
  EXPECT_TRUE(SegmentTouchesRect({34, 15, 34, 15, 4},
                                 r));  // a marker of radius 4, 5 px right of the last column
  EXPECT_FALSE(SegmentTouchesRect({35, 15, 35, 15, 4}, r));
  EXPECT_FALSE(SegmentTouchesRect({0, 40, 40, 25, 0}, r));  // passes below the corner
  EXPECT_FALSE(SegmentTouchesRect({35, 0, 50, 30, 0}, r));  // right of it
}

TEST(PlotLegend, TheFirstFreeCornerInOrder) {
  const int w = 120, h = 44;
  // Nothing drawn: top right.
  LegendPlacement p = PlaceLegend({}, kArea, w, h);
  EXPECT_FALSE(p.outside);
  EXPECT_TRUE(Same(p.box, {699 - 8 - w + 1, 58, w, h}));
  // A line from bottom left to top right (data rising to the last point): top left.
  const PixelSegment rising{100, 449, 699, 50, 1.5};
  p = PlaceLegend({rising}, kArea, w, h);
  EXPECT_FALSE(p.outside);
  EXPECT_TRUE(Same(p.box, {108, 58, w, h}));
  // And one from top left to bottom right: the bottom corners are taken too (the lines cross
  // the diagonals' ends), so outside, right of the area, level with its top.
  const PixelSegment falling{100, 50, 699, 449, 1.5};
  p = PlaceLegend({rising, falling}, kArea, w, h);
  EXPECT_TRUE(p.outside);
  EXPECT_TRUE(Same(p.box, {708, 50, w, h}));
  // A single marker in the top-right box is enough to move it.
  p = PlaceLegend({{650, 70, 650, 70, 4}}, kArea, w, h);
  EXPECT_TRUE(Same(p.box, {108, 58, w, h}));
  // Taller than the area: outside.
  EXPECT_TRUE(PlaceLegend({}, kArea, w, 500).outside);
}

TEST(PlotLegend, NoCornerBoxPlacedTouchesAnyDrawnSegment) {
  // Random segments, seeded: whenever the legend is inside, it touches none of them.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(100, 700), y(50, 450);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<PixelSegment> drawn;
    const int n = trial % 10;
    for (int i = 0; i < n; ++i) drawn.push_back({x(rng), y(rng), x(rng), y(rng), 1.5});
    const LegendPlacement p = PlaceLegend(drawn, kArea, 200, 100);
    if (p.outside) {
      ++outside;
      EXPECT_GE(p.box.x, kArea.x + kArea.width);
      continue;
    }
    ++inside;
    for (const auto& s : drawn) EXPECT_FALSE(SegmentTouchesRect(s, p.box)) << trial;
  }
  EXPECT_GT(inside, 50) << outside;  // both branches exercised
  EXPECT_GT(outside, 20) << inside;
}

/// Whether a pixel is one of a series' colours (or blended from one): not grey. The plots below
/// use the first three palette colours, none grey; everything else drawn is grey or black.
bool Coloured(const cv::Vec3b& p) { return p[0] != p[1] || p[1] != p[2]; }

/// Draws `series` with and without the legend; every pixel the legend changed must have been
/// background (grey) before it: no series pixel lies under the legend. Returns the placement.
LegendPlacement ExpectLegendHidesNothing(const std::vector<PlotSeries>& series, PlotOptions o) {
  test::TempDir dir;
  const LegendPlacement p = WriteLinePlot(dir / "with.png", series, o);
  o.legend = false;
  WriteLinePlot(dir / "without.png", series, o);
  const cv::Mat with = cv::imread(dir / "with.png", cv::IMREAD_COLOR),
                without = cv::imread(dir / "without.png", cv::IMREAD_COLOR);
  EXPECT_EQ(without.cols, o.width);
  EXPECT_EQ(with.cols, p.outside ? p.box.x + p.box.width + 8 : o.width);
  int changed = 0, hidden = 0;
  for (int y = 0; y < without.rows; ++y) {
    for (int x = 0; x < without.cols; ++x) {
      if (with.at<cv::Vec3b>(y, x) == without.at<cv::Vec3b>(y, x)) continue;
      ++changed;
      hidden += Coloured(without.at<cv::Vec3b>(y, x));
      // Only inside the legend's box.
      EXPECT_TRUE(x >= p.box.x && x < p.box.x + p.box.width && y >= p.box.y &&
                  y < p.box.y + p.box.height)
          << x << "," << y;
    }
  }
  EXPECT_GT(changed + (with.cols - without.cols), 0);  // a legend was drawn
  EXPECT_EQ(hidden, 0);
  return p;
}

TEST(PlotLegend, DataThroughTheTopRightCornerGetsTheLegendElsewhereAndNothingIsHidden) {
  // The paper reproduction's shape: errors rising with speed, the largest at the last point.
  const std::vector<double> speeds = {0, 1, 2, 5, 10, 30, 90, 180};
  std::vector<PlotSeries> s(3);
  for (int k = 0; k < 3; ++k) {
    s[k].name = "sensor " + std::to_string(k);
    for (double v : speeds)
      s[k].x.push_back(v), s[k].y.push_back(0.2 * (k + 1) + 0.01 * v * (k + 1)),
          s[k].spread.push_back(0.05);
  }
  PlotOptions o;
  o.title = "joint error vs speed";
  o.x_scale = XScale::kSymlog;
  const LegendPlacement p = ExpectLegendHidesNothing(s, o);
  EXPECT_FALSE(p.outside);
  EXPECT_LT(p.box.x, o.width / 2);  // top left
  // Data in every corner: the legend goes right of the plot area, the image wider.
  std::vector<PlotSeries> corners(2);
  corners[0] = {"rising", {0, 1}, {0, 1}, {}};
  corners[1] = {"falling", {0, 1}, {1, 0}, {}};
  EXPECT_TRUE(ExpectLegendHidesNothing(corners, PlotOptions{}).outside);
}

TEST(Plot, LargeXValuesAreLabelledFromABase) {
  // Absolute time stamps (a TUM RGB-D sequence): ticks from a round base, the label names it.
  test::TempDir dir;
  PlotSeries s{"q1", {1305031102.16, 1305031112.5}, {1, 2}, {}};
  PlotOptions o;
  o.x_label = "time [s]";
  WriteLinePlot(dir / "a.png", {s}, o);
  o.x_label = "time [s] (+1305031100)";  // what the plot writes itself
  s.x = {2.16, 12.5};                    // the same ticks relative to the base: the same image
  // (the x positions differ by rounding only at the last digit; compare the label row only)
  WriteLinePlot(dir / "b.png", {s}, o);
  const cv::Mat a = cv::imread(dir / "a.png"), b = cv::imread(dir / "b.png");
  ASSERT_EQ(a.size(), b.size());
  const cv::Rect labels(0, a.rows - 60, a.cols, 60);  // tick labels and the axis label
  EXPECT_EQ(cv::norm(a(labels), b(labels), cv::NORM_INF), 0);
}

}  // namespace
}  // namespace armsight::harness
