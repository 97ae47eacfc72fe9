// The articulated tracker's nearest-model-point searches (tracker/link_models.hpp), each against
// a brute-force oracle (exhaustive search over the link's model points) on seeded queries near
// the surface, anywhere in the link's bounds, and outside them: the k-d tree is exact; the
// distance field answers within a voxel diagonal of the nearest distance and never misses a
// point within the margin; neither answers beyond the margin or outside the bounds.
#include "tracker/link_models.hpp"

#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace armsight::tracker {
namespace {

struct Oracle {
  int index = -1;
  float distance = std::numeric_limits<float>::infinity();
};

Oracle BruteForceNearest(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& p) {
  Oracle o;
  for (size_t i = 0; i < points.size(); ++i) {
    const float d = (points[i] - p).norm();
    if (d < o.distance) o = {static_cast<int>(i), d};
  }
  return o;
}

/// Queries in the link frame: near the surface (a model point plus up to 1.5x the margin),
/// uniform in the grown bounds, and outside the bounds (up to 5 cm beyond one face).
std::vector<Eigen::Vector3f> Queries(const LinkModel& m, float margin, std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> u(0, 1), s(-1, 1);
  std::uniform_int_distribution<size_t> pick(0, m.points.size() - 1);
  std::vector<Eigen::Vector3f> q;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3f dir = Eigen::Vector3f(s(rng), s(rng), s(rng)).normalized();
    q.push_back(m.points[pick(rng)] + 1.5f * margin * u(rng) * dir);
    q.push_back(m.bounds.min() +
                m.bounds.sizes().cwiseProduct(Eigen::Vector3f(u(rng), u(rng), u(rng))));
    Eigen::Vector3f out =
        m.bounds.min() + m.bounds.sizes().cwiseProduct(Eigen::Vector3f(u(rng), u(rng), u(rng)));
    const int axis = k % 3;
    out[axis] = k % 2 ? m.bounds.max()[axis] + 1e-4f + 0.05f * u(rng)
                      : m.bounds.min()[axis] - 1e-4f - 0.05f * u(rng);
    q.push_back(out);
  }
  return q;
}

class LinkModelsSearch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new RobotModel(LoadRobot(armsight::test::BundledRobot()));
  }
  static void TearDownTestSuite() { delete robot_; }
  static RobotModel* robot_;
};
RobotModel* LinkModelsSearch::robot_ = nullptr;

TEST_F(LinkModelsSearch, KdTreeIsTheExactNearestPointWithinTheMargin) {
  ArticulatedConfig c;
  c.search = CorrespondenceSearch::kKdTree;
  const LinkModels models(*robot_, c);
  ASSERT_GE(models.models().size(), 6u);
  const float margin = static_cast<float>(c.max_correspondence_m);
  std::mt19937 rng(17);
  int found = 0, none = 0;
  for (size_t m = 0; m < models.models().size(); ++m) {
    const LinkModel& lm = models.models()[m];
    for (const Eigen::Vector3f& p : Queries(lm, margin, rng, 300)) {
      const Oracle o = BruteForceNearest(lm.points, p);
      const int i = models.Nearest(static_cast<int>(m), p);
      if (o.distance > margin * (1 + 1e-6f)) {
        EXPECT_EQ(i, -1) << "link " << m << ": nearest at " << o.distance
                         << " m, beyond the margin";
        ++none;
      } else if (o.distance < margin * (1 - 1e-6f)) {
        ASSERT_GE(i, 0) << "link " << m << ": a point at " << o.distance << " m missed";
        // Exact: the same distance (ties between equidistant points may pick either index).
        EXPECT_NEAR((lm.points[i] - p).norm(), o.distance, 1e-6f) << "link " << m;
        ++found;
      }
    }
  }
  EXPECT_GT(found, 1000);
  EXPECT_GT(none, 1000);
}

TEST_F(LinkModelsSearch, DistanceFieldIsWithinAVoxelDiagonalOfTheNearestPoint) {
  ArticulatedConfig c;  // the default search: the distance field, 3 mm voxels
  ASSERT_EQ(c.search, CorrespondenceSearch::kDistanceField);
  const LinkModels models(*robot_, c);
  const float margin = static_cast<float>(c.max_correspondence_m);
  // The field answers the nearest point to the centre of p's voxel, c: |p - c| <= h (the
  // half-diagonal), so |p - x_answer| <= |p - c| + |c - x_nearest(p)| <= 2h + d(p).
  const float diagonal = std::sqrt(3.0f) * static_cast<float>(c.field_voxel_m);
  std::mt19937 rng(23);
  int found = 0, none = 0, outside = 0;
  float worst_excess = 0;
  for (size_t m = 0; m < models.models().size(); ++m) {
    const LinkModel& lm = models.models()[m];
    for (const Eigen::Vector3f& p : Queries(lm, margin, rng, 300)) {
      const Oracle o = BruteForceNearest(lm.points, p);
      const int i = models.Nearest(static_cast<int>(m), p);
      if (!lm.bounds.contains(p)) {
        EXPECT_EQ(i, -1) << "link " << m << ": outside the bounds";
        EXPECT_GT(o.distance,
                  margin);  // and rightly so: the bounds are the points' grown by the margin
        ++outside;
        continue;
      }
      if (i < 0) {
        // No answer only where no point is within the margin.
        EXPECT_GT(o.distance, margin * (1 - 1e-6f))
            << "link " << m << ": a point at " << o.distance << " m missed";
        ++none;
        continue;
      }
      const float d = (lm.points[i] - p).norm();
      EXPECT_LE(d, o.distance + diagonal + 1e-6f) << "link " << m;
      EXPECT_LE(d, margin + diagonal + 1e-6f) << "link " << m;  // nothing far off
      worst_excess = std::max(worst_excess, d - o.distance);
      found += o.distance <= margin;
    }
  }
  EXPECT_GT(found, 1000);
  EXPECT_GT(none, 500);
  EXPECT_GT(outside, 1000);
  // Measured (900 queries per link; in all 3431 answered within the margin, 608 without an
  // answer, 2142 outside the bounds): at most 2.3 mm beyond the nearest point, under the proven
  // bound of 5.2 mm asserted above (the field is right by construction, not by luck of the
  // queries).
  EXPECT_GT(worst_excess, 0.0f);  // the field is approximate: the oracle does tell them apart
}

}  // namespace
}  // namespace armsight::tracker
