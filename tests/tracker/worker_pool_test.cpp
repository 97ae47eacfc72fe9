// The tracker's thread pool (tracker/worker_pool.hpp) and what runs on it: every task runs
// exactly once whatever the thread count, a failed task's exception reaches the caller, the
// chunks tile their range; and the articulated solver, the back-projection and the tracker give
// the same numbers, bit for bit, on one thread and on several (two routes to one result).
#include "tracker/worker_pool.hpp"

#include "tracker/articulated_solver.hpp"
#include "tracker/articulated_tracker.hpp"
#include "tracker/back_projection.hpp"
#include "tracker/link_models.hpp"
#include "tracker/observation.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace armsight::tracker {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Same bits (NaN equal to NaN).
bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

TEST(WorkerPool, EveryTaskRunsExactlyOnceOnEveryThreadCount) {
  for (const int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (const int tasks : {0, 1, 2, 7, 64, 1000}) {
      std::vector<std::atomic<int>> ran(static_cast<size_t>(tasks));
      for (int rep = 0; rep < 20; ++rep)
        pool.Run(tasks, [&](int t) { ran[static_cast<size_t>(t)].fetch_add(1); });
      for (int t = 0; t < tasks; ++t)
        ASSERT_EQ(ran[static_cast<size_t>(t)].load(), 20)
            << threads << " threads, task " << t << " of " << tasks;
    }
  }
}

TEST(WorkerPool, TheFirstFailedTaskByIndexIsRethrownAndThePoolGoesOn) {
  WorkerPool pool(3);
  std::atomic<int> ran{0};
  try {
    pool.Run(50, [&](int t) {
      ran.fetch_add(1);
      if (t == 17 || t == 31) throw std::runtime_error("task " + std::to_string(t));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) { EXPECT_STREQ(e.what(), "task 17"); }
  EXPECT_EQ(ran.load(), 50);  // the other tasks still ran
  std::atomic<int> again{0};
  pool.Run(10, [&](int) { again.fetch_add(1); });
  EXPECT_EQ(again.load(), 10);
}

TEST(WorkerPool, TheChunksTileTheirRangeInOrder) {
  WorkerPool pool(2);
  EXPECT_EQ(ChunkCount(nullptr, 1000), 1);
  EXPECT_EQ(ChunkCount(&pool, 1), 1);
  EXPECT_EQ(ChunkCount(&pool, 5), 5);
  EXPECT_EQ(ChunkCount(&pool, 1000), 8);
  for (const size_t n : {size_t{0}, size_t{1}, size_t{3}, size_t{8}, size_t{1001}}) {
    std::vector<int> owner(n, -1);
    std::vector<std::pair<size_t, size_t>> range(static_cast<size_t>(ChunkCount(&pool, n)));
    ForChunks(&pool, n, [&](size_t b, size_t e, int c) {
      range[static_cast<size_t>(c)] = {b, e};
      for (size_t i = b; i < e; ++i) owner[i] = c;
    });
    size_t at = 0;
    for (const auto& [b, e] : range) {
      EXPECT_EQ(b, at);
      EXPECT_LE(b, e);
      at = e;
    }
    EXPECT_EQ(at, n);
    for (size_t i = 0; i < n; ++i) EXPECT_GE(owner[i], 0) << i;
  }
}

/// One R200 frame pair of the paper's rig at a pose away from home.
struct PaperRig {
  test::RenderedWorld world{"paper_2xr200.yaml", "realsense_r200"};
  const ArticulatedConfig config{};
  const LinkModels models{world.robot(), config};
  const Eigen::VectorXd q_true = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  const FrameSet frames = world.Render(q_true, 0.0, 7);
};

TEST(WorkerPool, TheLinkModelsAreTheSameOnSeveralThreads) {
  // The tracker's setup: every link sampled, its field filled, side by side.
  test::RenderedWorld world{"paper_2xr200.yaml", "ideal"};
  ArticulatedConfig config;
  config.field_voxel_m = 0.005;  // a quicker field; the same code
  const LinkModels one(world.robot(), config);
  WorkerPool pool(3);
  const LinkModels many(world.robot(), config, &pool);
  ASSERT_EQ(many.models().size(), one.models().size());
  ASSERT_GE(one.models().size(), 6u);
  std::mt19937 rng(5);
  for (size_t m = 0; m < one.models().size(); ++m) {
    const LinkModel &a = one.models()[m], &b = many.models()[m];
    EXPECT_EQ(a.link, b.link);
    ASSERT_EQ(a.points.size(), b.points.size()) << m;
    EXPECT_EQ(
        std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(Eigen::Vector3f)), 0)
        << m;
    EXPECT_EQ(
        std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof(Eigen::Vector3f)),
        0)
        << m;
    EXPECT_EQ(a.sparse, b.sparse) << m;
    // The fields answer alike everywhere in and around the link's box.
    std::uniform_real_distribution<float> ux(a.bounds.min().x() - 0.01f,
                                             a.bounds.max().x() + 0.01f),
        uy(a.bounds.min().y() - 0.01f, a.bounds.max().y() + 0.01f),
        uz(a.bounds.min().z() - 0.01f, a.bounds.max().z() + 0.01f);
    int found = 0;
    for (int k = 0; k < 5000; ++k) {
      const Eigen::Vector3f p(ux(rng), uy(rng), uz(rng));
      const int i = one.Nearest(static_cast<int>(m), p);
      ASSERT_EQ(i, many.Nearest(static_cast<int>(m), p))
          << "link model " << m << " at " << p.transpose();
      found += i >= 0;
    }
    EXPECT_GT(found, 100) << m;
  }
}

TEST(WorkerPool, TheBackProjectionIsTheSameCloudOnSeveralThreads) {
  const PaperRig rig;
  const WorldCloud one = BackProject(rig.frames, rig.config.back_projection);
  ASSERT_GT(one.size(), 5000u);
  for (const int threads : {2, 3}) {
    WorkerPool pool(threads);
    const WorldCloud many = BackProject(rig.frames, rig.config.back_projection, &pool);
    ASSERT_EQ(many.size(), one.size()) << threads;
    EXPECT_EQ(many.camera, one.camera);
    EXPECT_EQ(
        std::memcmp(many.points.data(), one.points.data(), one.size() * sizeof(Eigen::Vector3f)), 0)
        << threads;
  }
}

TEST(WorkerPool, TheSolverGivesTheSameBitsOnSeveralThreads) {
  const PaperRig rig;
  const ArticulatedSolver one(rig.world.robot(), rig.models, rig.config);
  const Observation obs(rig.frames, rig.config);
  SolveInput in;
  in.q_start = rig.q_true + Eigen::VectorXd::Constant(6, 2 * kDeg);
  in.q_prediction = rig.q_true;
  in.max_iterations = 10;
  const SolveResult a = one.Solve(obs, in);
  ASSERT_GT(a.inliers, 1000);
  ASSERT_GE(a.iterations, 2);
  for (const int threads : {2, 3, 5}) {
    WorkerPool pool(threads);
    const ArticulatedSolver many(rig.world.robot(), rig.models, rig.config, &pool);
    const SolveResult b = many.Solve(obs, in);
    EXPECT_TRUE(SameBits(a.q, b.q)) << threads << " threads: " << (a.q - b.q).transpose();
    EXPECT_TRUE(SameBits(a.q_std, b.q_std)) << threads;
    EXPECT_EQ(a.cost, b.cost) << threads;
    EXPECT_EQ(a.residual_variance_m2, b.residual_variance_m2) << threads;
    EXPECT_EQ(a.inliers, b.inliers);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.inlier_fraction, b.inlier_fraction);
    EXPECT_EQ(a.model_match_fraction, b.model_match_fraction);
    // The probes: the cost at a point and along each joint.
    SolveInput at = in;
    at.q_start = a.q;
    EXPECT_EQ(one.Cost(obs, at, 2), many.Cost(obs, at, 2)) << threads;
    const ProbeBase base_one = one.Probe(obs, at, 2), base_many = many.Probe(obs, at, 2);
    EXPECT_EQ(base_one.cost, base_many.cost);
    for (int j = 0; j < 6; ++j) {
      for (const double d : {-5.0, 1.0, 10.0}) {
        EXPECT_EQ(one.CostAlong(obs, at, base_one, j, a.q[j] + d * kDeg),
                  many.CostAlong(obs, at, base_many, j, a.q[j] + d * kDeg))
            << threads << " threads, joint " << j + 1 << ", " << d << " deg";
      }
    }
  }
}

TEST(WorkerPool, TheTrackerGivesTheSameEstimatesOnTwoThreads) {
  // Moving at 60 deg/s on every joint: the fits, probes, searches and the filter over 8 frames.
  test::RenderedWorld world{"paper_2xr200.yaml", "realsense_r200"};
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2).finished();
  auto q_at = [&](double t) {
    return Eigen::VectorXd(q0 + Eigen::VectorXd::Constant(6, 60 * kDeg * t));
  };
  ArticulatedConfig two_threads;
  two_threads.threads = 2;
  ArticulatedTracker one(world.robot()), two(world.robot(), two_threads);
  if (std::thread::hardware_concurrency() >= 2) { EXPECT_EQ(two.threads(), 2); }
  EXPECT_EQ(one.threads(), 1);
  one.Reset(q0);
  two.Reset(q0);
  for (int i = 0; i < 8; ++i) {
    const FrameSet f = world.RenderMoving(q_at, i / 30.0, 300 + i);
    const TrackResult a = one.Update(f), b = two.Update(f);
    EXPECT_TRUE(SameBits(a.q, b.q)) << "frame " << i << ": " << (a.q - b.q).transpose();
    EXPECT_TRUE(SameBits(a.q_std, b.q_std)) << "frame " << i;
    EXPECT_EQ(a.iterations, b.iterations) << "frame " << i;
    EXPECT_LT((a.q - q_at(i / 30.0)).cwiseAbs().head(3).maxCoeff(), 1 * kDeg)
        << "frame " << i;  // and it tracks
  }
}

}  // namespace
}  // namespace armsight::tracker
