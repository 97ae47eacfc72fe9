// The articulated solver's probes (tracker/articulated_solver.hpp): the cost along one joint,
// which reuses the association of the links that joint does not move, is the very number a
// full association gives (two routes to one result), for every joint, inside and beyond the
// joint limits, with a prior and a box.
#include "tracker/articulated_solver.hpp"
#include "tracker/link_models.hpp"
#include "tracker/observation.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace armsight::tracker {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// The solver on one R200 frame pair of the paper's rig at a pose away from home.
struct PaperRigSolver {
  test::RenderedWorld world{"paper_2xr200.yaml", "realsense_r200"};
  const ArticulatedConfig config;
  const LinkModels models{world.robot(), config};
  const ArticulatedSolver solver{world.robot(), models, config};
  const Eigen::VectorXd q_true = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  const Observation obs{world.Render(q_true, 0.0, 7), config};
};

TEST(ArticulatedSolver, ACostAlongOneJointIsExactlyTheCostOfAFullAssociation) {
  const PaperRigSolver rig;
  const ArticulatedSolver& solver = rig.solver;
  const Observation& obs = rig.obs;
  const Eigen::VectorXd& q_true = rig.q_true;
  ASSERT_GT(obs.size(), 1000u);

  Prior prior;
  prior.q = q_true;
  prior.std = Eigen::VectorXd::Constant(6, 5 * kDeg);
  prior.std[5] = std::numeric_limits<double>::infinity();  // ignored
  SolveInput in;
  in.q_start = q_true + Eigen::VectorXd::Constant(6, 1.5 * kDeg);
  in.q_prediction = q_true;
  in.prior = &prior;
  in.lower = q_true - Eigen::VectorXd::Constant(6, 40 * kDeg);
  in.upper = q_true + Eigen::VectorXd::Constant(6, 40 * kDeg);
  in.max_iterations = 0;

  EXPECT_EQ(solver.Probe(obs, in).cost, solver.Solve(obs, in).cost);
  // Every point, and every 4th (the probes' thinning, probe_observed_points), with the probe
  // base made for all joints or for one.
  for (const int stride : {1, 4}) {
    for (const bool one_joint : {false, true}) {
      int changed = 0;
      for (int j = 0; j < 6; ++j) {
        std::vector<bool> joints;
        if (one_joint) {
          joints.assign(6, false);
          joints[j] = true;
        }
        const ProbeBase base = solver.Probe(obs, in, stride, joints);
        EXPECT_EQ(base.cost, solver.Cost(obs, in, stride));
        for (double d : {-60.0, -6.0, -1.0, -0.2, 0.0, 0.3, 2.0, 10.0, 60.0}) {  // ±60: beyond the box
          const double x = base.q[j] + d * kDeg;
          SolveInput at = in;
          at.q_start = base.q;
          at.q_start[j] = x;
          const double along = solver.CostAlong(obs, in, base, j, x);
          EXPECT_EQ(along, solver.Cost(obs, at, stride)) << "stride " << stride << ", joint " << j + 1 << ", " << d << " deg";
          changed += along != base.cost;
        }
      }
      EXPECT_GE(changed, 6 * 8 - 2) << "stride " << stride;  // the probes do move the cost (joint 6's small ones may not)
    }
  }
  // Every 4th point weighted by 4 is the whole set's cost, roughly (the data term keeps its weight).
  EXPECT_NEAR(solver.Cost(obs, in, 4) / solver.Cost(obs, in), 1.0, 0.05);
}

TEST(ArticulatedSolver, AProbeAlongAJointItsBaseWasNotMadeForIsAnError) {
  const PaperRigSolver rig;
  const ArticulatedSolver& solver = rig.solver;
  const Observation& obs = rig.obs;
  const Eigen::VectorXd& q = rig.q_true;
  SolveInput in;
  in.q_start = in.q_prediction = q;
  const ProbeBase base = solver.Probe(obs, in, 2, {false, false, false, true, false, false});
  EXPECT_NO_THROW(solver.CostAlong(obs, in, base, 3, q[3] + 0.1));
  try {
    solver.CostAlong(obs, in, base, 4, q[4] + 0.1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ArticulatedSolver::CostAlong: the probe base was not made for joint 5");
  }
}

}  // namespace
}  // namespace armsight::tracker
