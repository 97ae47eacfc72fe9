// Sweep axes with ranges and formulas (tools/harness/sweep/axis_formula.hpp): the arithmetic
// against hand-computed values, range spacing, the --set text each run gets, and exact messages.
#include "harness/sweep/axis_formula.hpp"
#include "harness/sweep/report.hpp"
#include "harness/sweep/sweep_file.hpp"
#include "harness/sweep/sweep_csv.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace armsight::harness {
namespace {

using test::ErrorOf;

TEST(SweepFormula, ArithmeticPrecedenceAndFunctions) {
  EXPECT_DOUBLE_EQ(EvalFormula("1 + 2 * 3", 0), 7);
  EXPECT_DOUBLE_EQ(EvalFormula("(1 + 2) * 3", 0), 9);
  EXPECT_DOUBLE_EQ(EvalFormula("2 ^ 3 ^ 2", 0), 512);  // right-associative
  EXPECT_DOUBLE_EQ(EvalFormula("-x^2", 3), -9);        // -(x^2), as in mathematics
  EXPECT_DOUBLE_EQ(EvalFormula("2^-1", 0), 0.5);
  EXPECT_DOUBLE_EQ(EvalFormula("x / pi", 180), 180 / M_PI);
  EXPECT_DOUBLE_EQ(EvalFormula("10 - 4 - 3", 0), 3);  // left-associative
  EXPECT_DOUBLE_EQ(EvalFormula("12 / 2 / 3", 0), 2);
  EXPECT_DOUBLE_EQ(EvalFormula("sqrt(x) + log(e) + log10(100) + abs(-2)", 16), 4 + 1 + 2 + 2);
  EXPECT_DOUBLE_EQ(EvalFormula("min(x, 3) + max(x, 3)", 5), 8);
  EXPECT_DOUBLE_EQ(EvalFormula("2.5e-3 * x", 2), 5e-3);
  EXPECT_NEAR(EvalFormula("sin(pi / 2) + cos(0) + tan(0) + exp(0)", 0), 3, 1e-15);
}

TEST(SweepFormula, ExactMessages) {
  EXPECT_EQ(ErrorOf([] { EvalFormula("x / pj", 1); }),
            "formula 'x / pj': unknown name 'pj' (use x, pi, e, or a function: sqrt, exp, log, "
            "log10, sin, cos, tan, abs, "
            "min, max) at column 5");
  EXPECT_EQ(ErrorOf([] { EvalFormula("x +", 1); }),
            "formula 'x +': expected a number, x or '(' at column 4");
  EXPECT_EQ(ErrorOf([] { EvalFormula("(x", 1); }), "formula '(x': expected ')' at column 3");
  EXPECT_EQ(ErrorOf([] { EvalFormula("x x", 1); }), "formula 'x x': unexpected 'x' at column 3");
  EXPECT_EQ(ErrorOf([] { EvalFormula("min(x)", 1); }),
            "formula 'min(x)': min takes 2 argument(s), got 1 at column 7");
  EXPECT_EQ(ErrorOf([] { EvalFormula("cosh(x)", 1); }),
            "formula 'cosh(x)': unknown function 'cosh' (sqrt, exp, log, log10, sin, cos, tan, "
            "abs, min, max) at column 1");
  EXPECT_EQ(ErrorOf([] { EvalFormula("1 / x", 0); }),
            "formula '1 / x' is not a finite number at x = 0");
}

TEST(SweepFormula, RangesAndTheirNumbers) {
  EXPECT_EQ(RangeValues(0, 1, 5, 0, false), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(RangeValues(0, 0.3, 0, 0.1, false),
            (std::vector<double>{0, 0.1, 0.2, 0.3}));  // 0.1 x 3 is 0.3
  const auto log = RangeValues(1, 1000, 4, 0, true);
  EXPECT_EQ(log, (std::vector<double>{1, 10, 100, 1000}));
  EXPECT_EQ(RangeValues(2, 2, 1, 0, false), (std::vector<double>{2}));
  EXPECT_EQ(ErrorOf([] { RangeValues(0, 10, 3, 0, true); }),
            "spacing: log needs from and to > 0, got from 0, to 10");
  EXPECT_EQ(ErrorOf([] { RangeValues(5, 1, 0, 1, false); }), "to (1) is below from (5)");
  EXPECT_EQ(ErrorOf([] { RangeValues(0, 1e9, 0, 1, false); }), "more than a million values");
  EXPECT_EQ(FormulaNumber(0.1), "0.1");
  EXPECT_EQ(FormulaNumber(180 / M_PI), "57.29577951308232");  // the shortest text that reads back
  EXPECT_EQ(FormulaNumber(10), "10");
  EXPECT_EQ(FormulaNumber(1e20), "1e+20");
  EXPECT_EQ(FormulaNumber(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(std::stod(FormulaNumber(1 / 3.0)), 1 / 3.0);
}

std::string WriteSweep(const test::TempDir& dir, const std::string& axes) {
  test::WriteText(dir / "base.yaml", "name: base\nseed: 3\n");
  test::WriteText(dir / "sweep.yaml", "name: s\nbase: base.yaml\naxes:\n" + axes);
  return dir / "sweep.yaml";
}

TEST(SweepFormula, ARangeAxisSetsEveryKeyByFormula) {
  test::TempDir dir;
  const SweepSpec spec =
      LoadSweep(WriteSweep(dir,
                           "  - name: speed\n"
                           "    range: {from: 1, to: 100, steps: 3, spacing: log}\n"
                           "    key: trajectory.segments.0.peak_speed_deg_s\n"
                           "    sets:\n"
                           "      trajectory.segments.0.amplitude_deg: \"[x/pi, 2*x, 0]\"\n"
                           "      belief.time.latency_s: [x / 1000]\n"));
  const auto grid = ExpandGrid(spec);
  ASSERT_EQ(grid.size(), 3u);
  EXPECT_EQ(grid[0].axis_values, std::vector<std::string>{"1"});
  EXPECT_EQ(grid[1].axis_values, std::vector<std::string>{"10"});
  EXPECT_EQ(grid[2].axis_values, std::vector<std::string>{"100"});
  const SetList& s = grid[1].sets;
  const auto value = [&](const std::string& key) {
    for (const auto& [k, v] : s) {
      if (k == key) return v;
    }
    return std::string("(none)");
  };
  EXPECT_EQ(value("trajectory.segments.0.peak_speed_deg_s"), "10");
  EXPECT_EQ(value("trajectory.segments.0.amplitude_deg"),
            "[" + FormulaNumber(10 / M_PI) + ", 20, 0]");
  EXPECT_EQ(value("belief.time.latency_s"), "[0.01]");
}

TEST(SweepFormula, AValueListWithFormulasAndTheErrors) {
  test::TempDir dir;
  const SweepSpec spec =
      LoadSweep(WriteSweep(dir,
                           "  - name: speed\n"
                           "    values: [0, 5]\n"
                           "    sets: {trajectory.segments.0.amplitude_deg: x/pi}\n"));
  const auto grid = ExpandGrid(spec);
  ASSERT_EQ(grid.size(), 2u);
  const SetList& sets = grid[1].sets;  // the axis's key, then seed
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0], (std::pair<std::string, std::string>{"trajectory.segments.0.amplitude_deg",
                                                          FormulaNumber(5 / M_PI)}));
  EXPECT_EQ(sets[1], (std::pair<std::string, std::string>{"seed", "3"}));
  const auto error = [&](const std::string& axes) {
    return ErrorOf([&] { LoadSweep(WriteSweep(dir, axes)); });
  };
  EXPECT_EQ(
      error("  - name: v\n    range: {from: 0, to: 1, steps: 2}\n    sets: {a.b: x/pj}\n"),
      dir / "sweep.yaml" +
          ":6: axes[0].sets.a.b: formula 'x/pj': unknown name 'pj' (use x, pi, e, or a function: "
          "sqrt, exp, log, log10, sin, cos, tan, abs, min, max) at column 3");
  EXPECT_EQ(error("  - name: v\n    range: {from: 0, to: 1, steps: 2, step: 1}\n    key: a\n"),
            dir / "sweep.yaml" + ":5: axes[0].range: give either 'steps' or 'step', not both");
  EXPECT_EQ(
      error("  - name: v\n    range: {from: 0, to: 1, steps: 2}\n    values: [1]\n    key: a\n"),
      dir / "sweep.yaml" + ":5: axes[0]: give either 'values' or 'range', not both");
  EXPECT_EQ(error("  - name: v\n    range: {from: 0, to: 1, steps: 2, spacing: log}\n    key: a\n"),
            dir / "sweep.yaml" +
                ":5: axes[0].range: spacing: log needs from and to > 0, got from 0, to 1");
  EXPECT_EQ(error("  - name: v\n    values: [a, b]\n    sets: {k: x}\n"),
            dir / "sweep.yaml" + ":5: axes[0].values[0]: expected a number, got 'a'");
}

}  // namespace
}  // namespace armsight::harness

namespace armsight::harness {
namespace {

// A curve's `where` keeps only the runs with those axis values (two routes to one point: the
// filtered curve's mean equals the mean of the matching rows by hand); bad names are named.
TEST(SweepCurveWhere, KeepsOnlyTheMatchingRuns) {
  test::TempDir dir;
  const std::string head =
      "name: w\nbase: " + test::SourceDir() +
      "/scenarios/paper_2xr200_static.yaml\n"
      "axes:\n  - {name: t, key: tracker.method, values: [paper, articulated]}\n"
      "  - {name: n, key: sensor.noise_scale, values: [0, 1]}\ncurves:\n";
  test::WriteText(dir / "w.yaml", head + "  - {x: n, y: tcp_rms_mm, where: {t: articulated}}\n");
  const SweepSpec spec = LoadSweep(dir / "w.yaml");
  ASSERT_EQ(spec.curves.size(), 1u);
  SweepTable table;
  table.header = {"id", "t", "n", "seed", "tcp_rms_mm", "status"};
  table.rows = {{"000-paper-0-s1", "paper", "0", "1", "10", "ok"},
                {"001-paper-1-s1", "paper", "1", "1", "20", "ok"},
                {"002-articulated-0-s1", "articulated", "0", "1", "1", "ok"},
                {"003-articulated-1-s1", "articulated", "1", "1", "2", "ok"}};
  const auto series = CurveSeries(spec, spec.curves[0], table, nullptr);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].y, (std::vector<double>{1, 2}));

  test::WriteText(dir / "v.yaml", head + "  - {x: n, y: tcp_rms_mm, where: {t: articulatd}}\n");
  const std::string e = ErrorOf([&] { LoadSweep(dir / "v.yaml"); });
  EXPECT_NE(e.find("curves[0].where.t: unknown value 'articulatd' (did you mean 'articulated'?)"),
            std::string::npos)
      << e;
  test::WriteText(
      dir / "u.yaml",
      head + "  - {x: n, y: tcp_rms_mm}\n  - {x: n, y: tcp_rms_mm, where: {t: paper}}\n");
  EXPECT_NE(ErrorOf([&] {
              LoadSweep(dir / "u.yaml");
            }).find("two curves are named 'tcp_rms_mm_vs_n' (their PNG): give one a `name`"),
            std::string::npos);
}

}  // namespace
}  // namespace armsight::harness
