// The CI regression check: tolerances, lost tracks, missing runs, baseline round trip.
#include "harness/sweep/regression.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {
using harness::RegressionItem;
using Verdict = harness::RegressionItem::Verdict;

harness::SweepTable Baseline() {
  harness::SweepTable t;
  t.header = {"id", "speed", "seed", "joint_rms_deg_mean", "tcp_rms_mm", "lost_events", "status"};
  t.rows = {{"000-0-s1", "0", "1", "0.5", "2.0", "0", "ok"},
            {"001-5-s1", "5", "1", "1.0", "4.0", "1", "ok"}};
  return t;
}

harness::RegressionSpec Spec() {
  harness::RegressionSpec s;
  s.baseline = "baseline.csv";
  s.tolerances = {
      {"joint_rms_deg_mean", {0.05, 0.25}}, {"tcp_rms_mm", {0.5, 0.25}}, {"lost_events", {0, 0}}};
  return s;
}

const RegressionItem* Find(const harness::RegressionResult& r, const std::string& id,
                           const std::string& metric) {
  for (const auto& i : r.items) {
    if (i.run_id == id && i.metric == metric) return &i;
  }
  return nullptr;
}

TEST(Regression, WithinTolerancePasses) {
  auto cur = Baseline();
  cur.rows[0][3] = "0.62";  // limit 0.5 + max(0.05, 0.25 * 0.5) = 0.625
  cur.rows[1][4] = "4.99";  // limit 4 + max(0.5, 1) = 5
  const auto r = harness::CompareToBaseline(cur, Baseline(), Spec());
  EXPECT_TRUE(r.passed()) << r.Table();
  EXPECT_EQ(r.Count(Verdict::kWorse), 0);
  EXPECT_NEAR(Find(r, "000-0-s1", "joint_rms_deg_mean")->limit, 0.625, 1e-12);
  EXPECT_EQ(r.Table(), "regression check passed (0 improved)\n");
}

TEST(Regression, WorseFailsNamingRunAndMetric) {
  auto cur = Baseline();
  cur.rows[0][3] = "0.63";
  const auto r = harness::CompareToBaseline(cur, Baseline(), Spec());
  EXPECT_FALSE(r.passed());
  const auto* item = Find(r, "000-0-s1", "joint_rms_deg_mean");
  ASSERT_NE(item, nullptr);
  EXPECT_EQ(item->verdict, Verdict::kWorse);
  EXPECT_EQ(r.Table(),
            "run       metric              baseline  now   limit  verdict\n"
            "000-0-s1  joint_rms_deg_mean  0.5       0.63  0.625  WORSE\n"
            "regression check FAILED: 1 problem(s) (0 improved)\n");
  cur.rows[0][3] = "";  // no value now: worse
  EXPECT_FALSE(harness::CompareToBaseline(cur, Baseline(), Spec()).passed());
}

TEST(Regression, BetterPassesAndIsReportedAsImproved) {
  auto cur = Baseline();
  cur.rows[1][3] = "0.5";
  const auto r = harness::CompareToBaseline(cur, Baseline(), Spec());
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(Find(r, "001-5-s1", "joint_rms_deg_mean")->verdict, Verdict::kImproved);
  EXPECT_NE(r.Table().find("001-5-s1  joint_rms_deg_mean  1         0.5  1.25   improved"),
            std::string::npos)
      << r.Table();
}

TEST(Regression, LostWhereNotLostFailsEvenWithoutATolerance) {
  auto cur = Baseline();
  cur.rows[0][5] = "1";
  auto spec = Spec();
  spec.tolerances.pop_back();  // no lost_events tolerance: the rule holds anyway
  auto r = harness::CompareToBaseline(cur, Baseline(), spec);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(Find(r, "000-0-s1", "lost_events")->verdict, Verdict::kNewlyLost);
  EXPECT_NE(r.Table().find("LOST (was 0)"), std::string::npos);
  // A run that was already lost once may stay lost once; more fails with abs 0.
  cur = Baseline();
  cur.rows[1][5] = "2";
  r = harness::CompareToBaseline(cur, Baseline(), Spec());
  EXPECT_EQ(Find(r, "001-5-s1", "lost_events")->verdict, Verdict::kWorse);
  EXPECT_TRUE(harness::CompareToBaseline(cur, Baseline(), spec).passed());
}

TEST(Regression, MissingOrFailedBaselineRunFails) {
  auto cur = Baseline();
  cur.rows.pop_back();
  auto r = harness::CompareToBaseline(cur, Baseline(), Spec());
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.Table(),
            "run       metric  baseline  now  limit  verdict\n"
            "001-5-s1  -       -         -    -      MISSING (not in the sweep)\n"
            "regression check FAILED: 1 problem(s) (0 improved)\n");
  cur = Baseline();
  cur.rows[1] = {"001-5-s1", "5", "1", "", "", "", "failed (exit 2)"};
  r = harness::CompareToBaseline(cur, Baseline(), Spec());
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.Table().find("MISSING (failed (exit 2))"), std::string::npos) << r.Table();
  // A run the baseline does not know is only noted.
  cur = Baseline();
  cur.rows.push_back({"002-9-s1", "9", "1", "9", "9", "9", "ok"});
  r = harness::CompareToBaseline(cur, Baseline(), Spec());
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.Count(Verdict::kNew), 1);
}

TEST(Regression, UpdatedBaselinePassesAndBadMetricIsAnError) {
  test::TempDir dir;
  auto cur = Baseline();
  cur.rows[0][3] = "0.9";  // would fail against the old baseline
  EXPECT_FALSE(harness::CompareToBaseline(cur, Baseline(), Spec()).passed());
  harness::WriteCsvAtomic(dir / "baseline.csv", cur);  // what --update-baseline does
  const auto stored = harness::ReadCsv(dir / "baseline.csv");
  EXPECT_EQ(stored.header, cur.header);
  EXPECT_EQ(stored.rows, cur.rows);
  EXPECT_TRUE(harness::CompareToBaseline(cur, stored, Spec()).passed());
  auto spec = Spec();
  spec.tolerances.push_back({"tcp_rms", {1, 0}});
  try {
    harness::CompareToBaseline(cur, stored, spec);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "regression.tolerances.tcp_rms: no such column in the baseline baseline.csv");
  }
}

}  // namespace
}  // namespace armsight
