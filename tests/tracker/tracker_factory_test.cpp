// Choosing a tracker by name (tracker/tracker_factory.hpp): both methods behind one interface,
// run on the same rendered frames, and the errors for a bad choice.
#include "tracker/tracker_factory.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

namespace armsight::tracker {
namespace {

TEST(TrackerFactory, UnknownMethodListsTheValidOnes) {
  TrackerConfig c;
  c.method = "icp";
  try {
    c.ValidateOrThrow();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "method: expected articulated or paper, got 'icp'");
  }
  TrackerConfig d;
  d.method = "paper";
  d.paper.max_iterations = 0;  // only the selected method's settings are checked
  EXPECT_THROW(d.ValidateOrThrow(), std::invalid_argument);
  d.method = "articulated";
  EXPECT_NO_THROW(d.ValidateOrThrow());
}

TEST(TrackerFactory, BothMethodsTrackTheSameNoiseFreeFrames) {
  test::RenderedWorld world("paper_2xr200.yaml", "ideal");
  const Eigen::VectorXd q_true = (Eigen::VectorXd(6) << 0.3, 0.25, -0.2, 0.4, 0.5, 0.3).finished();
  const FrameSet frames = world.Render(q_true, 0.0, 1);
  for (const std::string& method : TrackerMethods()) {
    TrackerConfig c;
    c.method = method;
    const std::unique_ptr<Tracker> tracker = MakeTracker(world.robot(), c);
    ASSERT_EQ(tracker->name(), method);
    Eigen::VectorXd q0 = q_true;
    q0.head(3).array() += 0.5 * M_PI / 180;  // joints 1-3: what the bare flange lets both see
    tracker->Reset(q0);
    TrackResult r;
    for (int k = 0; k < 3; ++k) r = tracker->Update(frames);
    EXPECT_FALSE(r.lost) << method;
    EXPECT_FALSE(r.no_observation) << method;
    EXPECT_LT((r.q - q_true).head(3).cwiseAbs().maxCoeff() * 180 / M_PI, 0.2) << method;
  }
}

}  // namespace
}  // namespace armsight::tracker
