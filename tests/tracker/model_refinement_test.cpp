// Online refinement of the link models (tracker/model_refinement.hpp) on rendered frames of the
// paper's rig: the accuracy it gives the model's own surface where the data agrees with it, and
// the surface it learns where the model has none.
#include "tracker/model_refinement.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <tuple>
#include <vector>

namespace armsight::tracker {
namespace {

using Key = std::tuple<float, float, float>;

Key KeyOf(const Eigen::Vector3f& p) { return {p.x(), p.y(), p.z()}; }

// The model is the robot here (the procedural model renders the frames and is the belief), so
// the data agrees with every part of it a camera sees. That agreement is measured at a pose the
// fit chose to agree: it cannot show how well the surface sits, and the model's own points keep
// the accuracy the user stated (docs/model_error.md). Taken as their accuracy, it made the std
// too small where a few patches set a joint (joint 4 6-10 deg off with a std of 1.7 deg).
TEST(ModelRefinement, TheModelsOwnSurfaceKeepsItsStatedAccuracyWhereTheDataAgreesWithIt) {
  test::RenderedWorld world("paper_2xr200.yaml");
  ArticulatedConfig config;
  config.model_accuracy_m = 0.02;
  const LinkModels original(world.robot(), config);
  LinkModels models(world.robot(), config);
  ModelRefiner refiner(world.robot(), models, config);
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  const Eigen::VectorXd q_std = Eigen::VectorXd::Zero(6);  // the pose known exactly
  for (int k = 0; k < config.refine.min_frames + 2; ++k) {
    const FrameSet frames = world.Render(q, k / 60.0, 1 + k);
    const Observation obs(frames, config);
    refiner.Learn(obs, q, q_std, config.refine.min_frames, /*rebuild=*/true, nullptr);
  }
  size_t own = 0, kept = 0, below_stated = 0, learned = 0, learned_fine = 0;
  for (size_t m = 0; m < models.models().size(); ++m) {
    const LinkModel& before = original.models()[m];
    const LinkModel& after = models.models()[m];
    ASSERT_EQ(after.accuracy.size(), after.points.size()) << "link model " << m;
    std::set<Key> own_points;
    for (const Eigen::Vector3f& p : before.points) own_points.insert(KeyOf(p));
    own += before.points.size();
    for (size_t i = 0; i < after.points.size(); ++i) {
      if (own_points.count(KeyOf(after.points[i]))) {
        ++kept;
        if (!(after.accuracy[i] >= 0.02f * (1 - 1e-6f)) && below_stated++ == 0) {
          ADD_FAILURE() << "link model " << m << ", own point " << i << " at "
                        << after.points[i].transpose() << ": accuracy " << after.accuracy[i]
                        << " m, below the stated 0.02 m";
        }
      } else {
        ++learned;
        learned_fine += after.accuracy[i] < 0.005f;
      }
    }
  }
  std::printf(
      "own points %zu, kept %zu (%zu below the stated accuracy); learned %zu (%zu within 5 mm)\n",
      own, kept, below_stated, learned, learned_fine);
  EXPECT_EQ(below_stated, 0u);
  // The data agrees with the model: most of its surface is kept (a quarter of its cells here
  // average noisy offsets beyond refine_max_offset_m and give way to learned surface).
  EXPECT_GT(kept, own / 2);
  EXPECT_GT(learned, 0u);
  // A learned cell is as good as the pose it was learned at and its cell (1 mm floor).
  EXPECT_EQ(learned_fine, learned);
}

}  // namespace
}  // namespace armsight::tracker
