// The articulated solver's probes (tracker/articulated_solver.hpp): the cost along one joint,
// which reuses the association of the links that joint does not move, is the very number a
// full association gives (two routes to one result), for every joint, inside and beyond the
// joint limits, with a prior and a box.
#include "tracker/articulated_solver.hpp"
#include "tracker/link_models.hpp"
#include "tracker/observation.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace armsight::tracker {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// The solver on one R200 frame pair of the paper's rig at a pose away from home.
struct PaperRigSolver {
  test::RenderedWorld world{"paper_2xr200.yaml", "realsense_r200"};
  const ArticulatedConfig config{};
  const LinkModels models{world.robot(), config};
  const ArticulatedSolver solver{world.robot(), models, config};
  const Eigen::VectorXd q_true = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  const FrameSet frames = world.Render(q_true, 0.0, 7);  // the observation keeps a reference
  const Observation obs{frames, config};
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
        for (double d :
             {-60.0, -6.0, -1.0, -0.2, 0.0, 0.3, 2.0, 10.0, 60.0}) {  // ±60: beyond the box
          const double x = base.q[j] + d * kDeg;
          SolveInput at = in;
          at.q_start = base.q;
          at.q_start[j] = x;
          const double along = solver.CostAlong(obs, in, base, j, x);
          EXPECT_EQ(along, solver.Cost(obs, at, stride))
              << "stride " << stride << ", joint " << j + 1 << ", " << d << " deg";
          changed += along != base.cost;
        }
      }
      EXPECT_GE(changed, 6 * 8 - 2)
          << "stride " << stride;  // the probes do move the cost (joint 6's small ones may not)
    }
  }
  // Every 4th point weighted by 4 is the whole set's cost, roughly (the data term keeps its
  // weight).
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

TEST(ArticulatedSolver, TheRayGradientLeavesTheCostAsTheNearestPointGivesIt) {
  // ray_partner_gradient_only changes the step's direction only: every cost (and so every probe)
  // is the nearest-point cost, bit for bit, while the fit goes elsewhere.
  const PaperRigSolver rig;
  ArticulatedConfig nearest = rig.config;
  nearest.ray_partner_max_shift_m = 0;
  ArticulatedConfig ray = rig.config;
  ray.ray_partner_max_shift_m = 0.01;
  ray.ray_partner_gradient_only = true;
  const ArticulatedSolver a(rig.world.robot(), rig.models, nearest),
      b(rig.world.robot(), rig.models, ray);
  SolveInput in;
  in.q_prediction = rig.q_true;
  for (const double d : {0.0, 0.5, 2.0}) {
    in.q_start = rig.q_true + Eigen::VectorXd::Constant(6, d * kDeg);
    EXPECT_EQ(a.Cost(rig.obs, in), b.Cost(rig.obs, in)) << d << " deg";
    EXPECT_EQ(a.Cost(rig.obs, in, 2), b.Cost(rig.obs, in, 2)) << d << " deg";
  }
  in.max_iterations = 8;
  EXPECT_GT((a.Solve(rig.obs, in).q - b.Solve(rig.obs, in).q).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(ArticulatedSolver, TheRayGradientRemovesMostOfTheNoiseBiasOfTheRoundForearm) {
  // The home pose, held still: joint 4 turns the round forearm about its own axis. Depth noise
  // along the rays correlates the nearest-point gradient with the residual, and the fit sits off
  // by a bias that averaging frames does not remove (docs/performance.md, "Joint 4's bias").
  // 24 R200 frame sets with their own noise, each fitted from the truth.
  test::RenderedWorld world("paper_2xr200.yaml", "realsense_r200");
  ArticulatedConfig nearest;
  nearest.ray_partner_max_shift_m = 0;
  ArticulatedConfig ray = nearest;
  ray.ray_partner_max_shift_m = 0.01;
  ray.ray_partner_gradient_only = true;
  const LinkModels models(world.robot(), nearest);
  const ArticulatedSolver a(world.robot(), models, nearest), b(world.robot(), models, ray);
  const Eigen::VectorXd q_true = Eigen::VectorXd::Zero(6);
  SolveInput in;
  in.q_start = in.q_prediction = q_true;
  in.max_iterations = 8;
  constexpr int kSets = 24;
  double sum_a = 0, sum_b = 0, sq_a = 0;
  for (int k = 0; k < kSets; ++k) {
    const FrameSet frames = world.Render(q_true, k / 60.0, 11);
    const Observation obs(frames, nearest);
    const double ea = a.Solve(obs, in).q[3] - q_true[3], eb = b.Solve(obs, in).q[3] - q_true[3];
    sum_a += ea;
    sum_b += eb;
    sq_a += ea * ea;
  }
  const double bias_a = sum_a / kSets, bias_b = sum_b / kSets;
  const double se_a = std::sqrt(std::max(sq_a / kSets - bias_a * bias_a, 0.0) / kSets);
  // What the noise adds: against the fit on noise-free depth (ideal sensor), which has a small
  // bias of its own (the 4 mm model sampling).
  test::RenderedWorld ideal_world("paper_2xr200.yaml", "ideal");
  const FrameSet ideal_frames = ideal_world.Render(q_true);
  const Observation ideal(ideal_frames, nearest);
  const double floor_a = a.Solve(ideal, in).q[3] - q_true[3],
               floor_b = b.Solve(ideal, in).q[3] - q_true[3];
  EXPECT_LT(std::abs(floor_a), 0.2 * kDeg);
  EXPECT_LT(std::abs(floor_b), 0.2 * kDeg);
  // The nearest point's noise bias is real (about -0.35 deg, many standard errors); the ray
  // gradient leaves about half of it (measured: -0.176 of -0.348 deg, 0.51, with
  // model_to_observation_own_link; below 0.5 without it).
  EXPECT_LT(bias_a - floor_a, -0.15 * kDeg);
  EXPECT_GT(std::abs(bias_a - floor_a), 3 * se_a);
  EXPECT_LT(std::abs(bias_b - floor_b), 0.6 * std::abs(bias_a - floor_a))
      << "bias " << bias_a / kDeg << " vs " << bias_b / kDeg << " deg, noise-free "
      << floor_a / kDeg << " vs " << floor_b / kDeg << " deg";
}

}  // namespace
}  // namespace armsight::tracker
