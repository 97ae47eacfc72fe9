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

TEST(ArticulatedSolver, ACostAlongOneJointIsExactlyTheCostOfAFullAssociation) {
  test::RenderedWorld world("paper_2xr200.yaml", "realsense_r200");
  const ArticulatedConfig config;
  const LinkModels models(world.robot(), config);
  const ArticulatedSolver solver(world.robot(), models, config);
  const Eigen::VectorXd q_true = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  const Observation obs(world.Render(q_true, 0.0, 7), config);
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

  const ProbeBase base = solver.Probe(obs, in);
  EXPECT_EQ(base.cost, solver.Cost(obs, in));
  EXPECT_EQ(base.cost, solver.Solve(obs, in).cost);
  int changed = 0;
  for (int j = 0; j < 6; ++j) {
    for (double d : {-60.0, -6.0, -1.0, -0.2, 0.0, 0.3, 2.0, 10.0, 60.0}) {  // ±60: beyond the box
      const double x = base.q[j] + d * kDeg;
      SolveInput at = in;
      at.q_start = base.q;
      at.q_start[j] = x;
      const double along = solver.CostAlong(obs, in, base, j, x);
      EXPECT_EQ(along, solver.Cost(obs, at)) << "joint " << j + 1 << ", " << d << " deg";
      changed += along != base.cost;
    }
  }
  EXPECT_GE(changed, 6 * 8 - 2);  // the probes do move the cost (joint 6's small ones may not)
}

}  // namespace
}  // namespace armsight::tracker
