// The PNG line-plot writer: size, series colours, NaN handling, determinism, errors.
#include "harness/outputs/plot.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>

namespace armsight {
namespace {
using harness::PlotOptions;
using harness::PlotSeries;

int CountColor(const cv::Mat& img, harness::PlotColor c) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      n += p[0] == c.b && p[1] == c.g && p[2] == c.r;
    }
  }
  return n;
}

std::vector<PlotSeries> ThreeSeries() {
  const std::vector<double> speeds = {0, 1, 2, 5, 10, 30, 90, 180};
  std::vector<PlotSeries> s(3);
  for (int k = 0; k < 3; ++k) {
    s[k].name = "series " + std::to_string(k);
    for (double v : speeds) {
      s[k].x.push_back(v);
      s[k].y.push_back(0.2 * (k + 1) + 0.01 * v);
      s[k].spread.push_back(0.05);
    }
  }
  return s;
}

TEST(Plot, WritesPngOfRequestedSizeWithSeriesColours) {
  test::TempDir dir;
  PlotOptions o;
  o.title = "joint error vs speed";
  o.x_label = "speed (deg/s)";
  o.y_label = "rms (deg)";
  o.width = 640;
  o.height = 400;
  o.x_scale = harness::XScale::kSymlog;
  harness::WriteLinePlot(dir / "p.png", ThreeSeries(), o);
  const cv::Mat img = cv::imread(dir / "p.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 400);
  for (int k = 0; k < 3; ++k)
    EXPECT_GT(CountColor(img, harness::SeriesColor(k)), 100) << "series " << k;
  EXPECT_EQ(CountColor(img, harness::SeriesColor(3)), 0);  // no fourth series
}

TEST(Plot, SameDataGivesIdenticalBytesAndScalesDiffer) {
  test::TempDir dir;
  PlotOptions o;
  harness::WriteLinePlot(dir / "a.png", ThreeSeries(), o);
  harness::WriteLinePlot(dir / "b.png", ThreeSeries(), o);
  EXPECT_EQ(test::ReadText(dir / "a.png"), test::ReadText(dir / "b.png"));
  o.x_scale = harness::XScale::kSymlog;
  harness::WriteLinePlot(dir / "c.png", ThreeSeries(), o);
  EXPECT_NE(test::ReadText(dir / "a.png"), test::ReadText(dir / "c.png"));
  // Categorical: x is the index of a label.
  PlotOptions cat;
  cat.x_scale = harness::XScale::kCategorical;
  cat.x_categories = {"paper", "articulated"};
  harness::WriteLinePlot(dir / "d.png", {{"tof", {0, 1}, {1.0, 0.5}, {}}}, cat);
  EXPECT_FALSE(cv::imread(dir / "d.png").empty());
}

// Twenty long category names (a sweep of named gaps): written vertically so that they do not
// overlap, and no line joins categories (they are not a continuum): points only.
TEST(Plot, ManyCategoriesGetVerticalLabelsAndNoLines) {
  test::TempDir dir;
  PlotOptions cat;
  cat.x_scale = harness::XScale::kCategorical;
  PlotSeries s{"s", {}, {}, {}};
  for (int i = 0; i < 20; ++i) {
    cat.x_categories.push_back("realistic_cell_" + std::to_string(i));
    s.x.push_back(i);
    s.y.push_back(1 + i % 3);
  }
  harness::WriteLinePlot(dir / "cat.png", {s}, cat);
  const cv::Mat img = cv::imread(dir / "cat.png");
  ASSERT_FALSE(img.empty());
  const int markers = CountColor(img, harness::SeriesColor(0));
  EXPECT_GT(markers, 20 * 30);
  EXPECT_LT(markers,
            20 * 70);  // a 4 px disc each; a 2 px line through 20 points would add thousands
  int text_rows = 0;   // rows with dark (text) pixels in the lower third: the vertical labels
  for (int y = img.rows * 2 / 3; y < img.rows; ++y) {
    bool dark = false;
    for (int x = 0; x < img.cols && !dark; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      dark = p[0] < 100 && p[1] < 100 && p[2] < 100;
    }
    text_rows += dark;
  }
  EXPECT_GT(text_rows, 80);
}

TEST(Plot, LogYAxisPlacesDecadesEvenly) {
  test::TempDir dir;
  PlotOptions o;
  o.y_log = true;
  // 1, 10, 100: on a log axis a straight diagonal (its pixels centred at mid height); on a linear
  // one the first two hug the bottom.
  const std::vector<PlotSeries> s = {{"s", {0, 1, 2}, {1.0, 10.0, 100.0}, {}}};
  harness::WriteLinePlot(dir / "log.png", s, o);
  o.y_log = false;
  harness::WriteLinePlot(dir / "lin.png", s, o);
  const harness::PlotColor c = harness::SeriesColor(0);
  auto mean_row = [&](const std::string& png) {
    const cv::Mat img = cv::imread(png);
    double sum = 0;
    int n = 0;
    for (int y = 0; y < img.rows; ++y) {
      for (int x = 0; x < img.cols; ++x) {
        const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
        if (p[0] == c.b && p[1] == c.g && p[2] == c.r) sum += y, ++n;
      }
    }
    return n ? sum / n : -1.0;
  };
  const double log_row = mean_row(dir / "log.png"), lin_row = mean_row(dir / "lin.png");
  ASSERT_GT(log_row, 0);
  EXPECT_NEAR(log_row, 500 / 2.0, 40);  // the default 500 px height; plot area roughly centred
  EXPECT_GT(lin_row, log_row + 40);
}

TEST(Plot, NanPointsAreSkipped) {
  test::TempDir dir;
  const double nan = std::nan("");
  PlotOptions o;
  // A NaN y and a NaN x both drop the point (and break the line there): the same picture, and
  // the y = 5 of the point with NaN x does not stretch the axis.
  harness::WriteLinePlot(dir / "a.png", {{"s", {0, 1, 2}, {1, nan, 2}, {}}}, o);
  harness::WriteLinePlot(dir / "b.png", {{"s", {0, nan, 2}, {1, 5, 2}, {}}}, o);
  EXPECT_EQ(test::ReadText(dir / "a.png"), test::ReadText(dir / "b.png"));
  harness::WriteLinePlot(dir / "c.png", {{"s", {0, 2}, {1, 2}, {}}}, o);
  EXPECT_NE(test::ReadText(dir / "a.png"),
            test::ReadText(dir / "c.png"));  // there the line joins them
  EXPECT_NO_THROW(
      harness::WriteLinePlot(dir / "d.png", {{"all nan", {0, 1}, {nan, nan}, {nan, nan}}}, o));
}

TEST(Plot, ErrorsNameTheFileOrSeries) {
  test::TempDir dir;
  try {
    harness::WriteLinePlot("/nonexistent/folder/p.png", ThreeSeries(), {});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot write plot /nonexistent/folder/p.png");
  }
  try {
    harness::WriteLinePlot(dir / "p.png", {{"bad", {0, 1}, {1}, {}}}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "plot " + (dir / "p.png") +
                  ": series 'bad': expected x, y (and spread) of equal length, got 2, 1");
  }
}

TEST(Plot, NiceTicks) {
  const auto t = harness::NiceTicks(0, 1, 5);
  ASSERT_EQ(t.size(), 6u);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], 0.2 * static_cast<double>(i), 1e-12);
  const auto u = harness::NiceTicks(0.13, 0.87, 6);
  ASSERT_EQ(u.size(), 4u);
  EXPECT_NEAR(u.front(), 0.2, 1e-12);
  EXPECT_NEAR(u.back(), 0.8, 1e-12);
  const auto v = harness::NiceTicks(-30, 180, 8);
  ASSERT_EQ(v.size(), 4u);  // step 50: the first 1-2-2.5-5 step at or above (180 + 30) / 8
  EXPECT_NEAR(v.front(), 0, 1e-12);
  EXPECT_NEAR(v.back(), 150, 1e-9);
}

}  // namespace
}  // namespace armsight
