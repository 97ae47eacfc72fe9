#include "tracker/paper_icp_tracker.hpp"

#include "config/check.hpp"

#include "robots/kinematics.hpp"
#include "robots/link_cloud.hpp"
#include "tracker/joint_rotation.hpp"

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace armsight::tracker {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// PCL's search::KdTree interface (what IterativeClosestPoint takes) over a nanoflann tree: PCL's
// FLANN enters an OpenMP region for every single-point query, which made the ICP 5-10x slower.
// Only what ICP and this file use is implemented: setInputCloud and the 1-nearest search.
class Tree : public pcl::search::KdTree<pcl::PointXYZ> {
 public:
  using Ptr = std::shared_ptr<Tree>;
  using pcl::search::KdTree<pcl::PointXYZ>::nearestKSearch;
  Tree() : pcl::search::KdTree<pcl::PointXYZ>(false) {}
  void setInputCloud(const PointCloudConstPtr& cloud,
                     const IndicesConstPtr& indices = IndicesConstPtr()) override {
    input_ = cloud;
    indices_ = indices;  // ignored: ICP here always searches whole clouds
    adaptor_.cloud = cloud.get();
    index_ = std::make_unique<Index>(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    index_->buildIndex();
  }
  int nearestKSearch(const pcl::PointXYZ& p, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override {
    k_indices.resize(static_cast<size_t>(std::max(k, 0)));
    k_sqr_distances.resize(k_indices.size());
    if (!index_ || k <= 0) return 0;
    std::vector<unsigned int> idx(k_indices.size());
    const size_t n =
        index_->knnSearch(p.data, static_cast<size_t>(k), idx.data(), k_sqr_distances.data());
    k_indices.resize(n);
    k_sqr_distances.resize(n);
    for (size_t i = 0; i < n; ++i) k_indices[i] = static_cast<pcl::index_t>(idx[i]);
    return static_cast<int>(n);
  }

 private:
  struct Adaptor {
    const Cloud* cloud = nullptr;
    size_t kdtree_get_point_count() const { return cloud->size(); }
    float kdtree_get_pt(size_t i, size_t d) const { return (*cloud)[i].data[d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>, Adaptor, 3>;
  Adaptor adaptor_;
  std::unique_ptr<Index> index_;
};

template <typename T>
[[noreturn]] void Fail(const std::string& field, const std::string& expected, T got) {
  std::ostringstream s;
  s << got;
  config::Check("paper.").Fail(field, expected, s.str());
}

// PCL IterativeClosestPoint with its iteration count visible. Double precision: the transform
// is accumulated over up to 100 iterations (and float SVD trips GCC 12's -Warray-bounds in
// Eigen's Umeyama).
class CountingIcp : public pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double> {
 public:
  int iterations() const { return nr_iterations_; }
};

// PCL prints "Not enough correspondences" and the like; libraries never print. The verbosity is
// process-global, so it is restored on exit.
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

Cloud::Ptr ToPcl(const std::vector<Eigen::Vector3f>& points) {
  Cloud::Ptr c(new Cloud);
  c->reserve(points.size());
  for (const Eigen::Vector3f& p : points) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return c;
}

struct Fit {
  int inliers = 0;
  double sum_sq = 0;  // m²
};

// Model points (link frame) posed by T_world_link against the observed cloud: the pairs within
// the gate.
Fit Inliers(const Cloud& model, const Eigen::Isometry3f& T_world_link, Tree& tree, double gate_m) {
  Fit f;
  pcl::Indices index(1);
  std::vector<float> d2(1);
  const float gate2 = static_cast<float>(gate_m * gate_m);
  for (const pcl::PointXYZ& p : model) {
    const Eigen::Vector3f w = T_world_link * p.getVector3fMap();
    if (tree.nearestKSearch(pcl::PointXYZ(w.x(), w.y(), w.z()), 1, index, d2) == 1 &&
        d2[0] <= gate2) {
      ++f.inliers;
      f.sum_sq += d2[0];
    }
  }
  return f;
}

}  // namespace

// PaperIcpConfig::ValidateOrThrow: tracker/paper_icp_config.cpp

struct PaperIcpTracker::Impl {
  struct LinkModel {
    int link = -1;            // index into robot.links
    int q_index = -1;         // the parent joint's entry in q
    Eigen::Vector3d axis;     // joint axis, unit, joint (= child link) frame
    Cloud::Ptr cloud;         // model points, link frame
    Eigen::AlignedBox3f box;  // of the model points, link frame
  };
  std::vector<LinkModel> links;

  /// The observed cloud a link is matched against: all of it (the paper), or with a crop margin
  /// the points in the link's box grown by it, at T_world_link.
  struct Targets {
    Cloud::Ptr all;
    Tree::Ptr all_tree;
    double crop_margin_m = 0;
    void For(const LinkModel& m, const Eigen::Isometry3f& T_world_link, Cloud::Ptr& cloud,
             Tree::Ptr& tree) const;
  };

  /// One link's step of the sweep down the chain: ICP of its model against the observed cloud
  /// from its pose at q, and the rotation about its joint axis that ICP's correction holds,
  /// added to q (Eqs. 2-6). Returns whether ICP converged; `match` says what happened.
  static bool MatchLink(const RobotModel& robot, const PaperIcpConfig& config, const LinkModel& m,
                        const Targets& targets, Eigen::VectorXd& q, PaperLinkMatch& match,
                        int& iterations);
};

void PaperIcpTracker::Impl::Targets::For(const LinkModel& m, const Eigen::Isometry3f& T_world_link,
                                         Cloud::Ptr& cloud, Tree::Ptr& tree) const {
  if (crop_margin_m <= 0) {
    cloud = all;
    tree = all_tree;
    return;
  }
  Eigen::AlignedBox3f box = m.box;
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant(static_cast<float>(crop_margin_m));
  box.min() -= margin;
  box.max() += margin;
  const Eigen::Isometry3f T_link_world = T_world_link.inverse();
  cloud.reset(new Cloud);
  for (const pcl::PointXYZ& p : *all) {
    if (box.contains(T_link_world * p.getVector3fMap())) cloud->push_back(p);
  }
  tree.reset(new Tree);
  if (!cloud->empty()) tree->setInputCloud(cloud);
}

bool PaperIcpTracker::Impl::MatchLink(const RobotModel& robot, const PaperIcpConfig& config,
                                      const LinkModel& m, const Targets& targets,
                                      Eigen::VectorXd& q, PaperLinkMatch& match, int& iterations) {
  const double gate = config.max_correspondence_distance_m;
  match = PaperLinkMatch{};
  match.link = robot.links[m.link].name;
  match.q_index = m.q_index;
  match.model_points = static_cast<int>(m.cloud->size());
  // Eq. (2): the link's pose from the chain at the current estimate, which already holds the
  // rotations found for the links before it (Eq. 4).
  const Eigen::Isometry3d T_world_link = ForwardKinematics(robot, q)[m.link];
  const Eigen::Isometry3f guess = T_world_link.cast<float>();  // for the crop and the gate check
  Cloud::Ptr target;
  Tree::Ptr tree;
  targets.For(m, guess, target, tree);
  if (static_cast<int>(target->size()) < config.min_correspondences ||
      Inliers(*m.cloud, guess, *tree, gate).inliers < config.min_correspondences) {
    return false;  // nothing to match: the joint is held
  }
  CountingIcp icp;
  icp.setMaxCorrespondenceDistance(gate);
  icp.setMaximumIterations(config.max_iterations);
  icp.setTransformationEpsilon(config.transformation_epsilon);
  icp.setEuclideanFitnessEpsilon(config.euclidean_fitness_epsilon);
  icp.setInputSource(m.cloud);
  icp.setInputTarget(target);
  icp.setSearchMethodTarget(tree, /*force_no_recompute=*/true);
  Cloud aligned;
  icp.align(aligned, T_world_link.matrix());
  using Criteria = pcl::registration::DefaultConvergenceCriteria<double>;
  const auto state = icp.getConvergeCriteria()->getConvergenceState();
  match.matched = true;
  match.iterations = icp.iterations();
  match.converged = icp.hasConverged() && (state == Criteria::CONVERGENCE_CRITERIA_TRANSFORM ||
                                           state == Criteria::CONVERGENCE_CRITERIA_ABS_MSE ||
                                           state == Criteria::CONVERGENCE_CRITERIA_REL_MSE);
  iterations += match.iterations;
  const Eigen::Matrix4d F = icp.getFinalTransformation();
  if (!F.allFinite()) {
    // A non-finite ICP result is no match: the joint is held and the link does not count.
    match.matched = false;
    match.converged = false;
    return false;
  }
  // ICP's correction D = F G^-1 (world frame), seen in the joint frame: G^-1 D G = G^-1 F,
  // i.e. Eq. (3) solved for T_alpha. Eq. (6): keep only its rotation about the joint axis
  // (the swing and the translation are discarded).
  const Eigen::Matrix3d R_link_correction =
      T_world_link.linear().transpose() * F.topLeftCorner<3, 3>();
  match.alpha_rad = TwistAngle(R_link_correction, m.axis);
  // Eq. (4): the joint's transform becomes ^{n-1}T_n T_alpha; the children follow through
  // the chain (Eq. 2) when they are posed.
  double& qj = q[m.q_index];
  qj += match.alpha_rad;
  if (config.clamp_to_limits) {
    qj = std::clamp(qj, robot.LowerLimits()[m.q_index], robot.UpperLimits()[m.q_index]);
  }
  return match.converged;
}

PaperIcpTracker::PaperIcpTracker(const RobotModel& robot, PaperIcpConfig config)
    : robot_(robot), config_(std::move(config)), q_(Eigen::VectorXd::Zero(robot.dof())),
      impl_(new Impl) {
  config_.ValidateOrThrow();
  LinkCloudOptions options;
  options.resolution = config_.model_resolution_m;
  options.view_subdivisions = config_.model_view_subdivisions;
  for (const std::string& name : config_.links) {
    const int l = robot_.FindLink(name);
    if (l < 0) Fail("links", "links of " + robot_.name, "'" + name + "'");
    const Link& link = robot_.links[l];
    if (link.visual.empty())
      Fail("links", "links with a visual mesh", "'" + name + "' without one");
    const Joint* j = link.parent_joint >= 0 ? &robot_.joints[link.parent_joint] : nullptr;
    if (!j || j->q_index < 0 ||
        (j->type != JointType::kRevolute && j->type != JointType::kContinuous))
      Fail("links", "links whose parent joint is a revolute joint of q", "'" + name + "'");
    Impl::LinkModel m;
    m.link = l;
    m.q_index = j->q_index;
    m.axis = j->axis.normalized();
    m.cloud.reset(new Cloud);
    for (const Eigen::Vector3d& p : SampleLinkCloud(link.visual, options).points) {
      m.cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                       static_cast<float>(p.z())));
      m.box.extend(p.cast<float>());
    }
    impl_->links.push_back(m);
  }
}

PaperIcpTracker::~PaperIcpTracker() = default;

void PaperIcpTracker::Reset(const Eigen::VectorXd& q0) {
  CheckJointVector(robot_, q0);
  q_ = q0;
  last_links_.clear();
}

std::vector<int> PaperIcpTracker::ModelPointCounts() const {
  std::vector<int> n;
  for (const auto& m : impl_->links) n.push_back(static_cast<int>(m.cloud->size()));
  return n;
}

TrackResult PaperIcpTracker::Update(const FrameSet& frames,
                                    const Prior* /*prior: the paper has none*/) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_ms = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
  };
  TrackResult r;
  r.q = q_;
  r.q_std = Eigen::VectorXd::Constant(robot_.dof(), std::numeric_limits<double>::quiet_NaN());

  // Preprocessing: back-projection into the base frame (the paper's plane calibration gives the
  // same), table removal, voxel grid, outlier removal.
  const FilteredCloud observed =
      FilterCloud(BackProject(frames, config_.back_projection), config_.filter);
  r.points = static_cast<int>(observed.size());
  if (r.points < config_.min_points) {
    r.no_observation = true;
    r.time_ms = elapsed_ms();
    return r;
  }

  QuietPcl quiet;
  const double gate = config_.max_correspondence_distance_m;
  Impl::Targets targets;
  targets.all = ToPcl(observed.points);
  targets.all_tree.reset(new Tree);
  targets.all_tree->setInputCloud(targets.all);
  targets.crop_margin_m = config_.crop_margin_m;

  // The paper's sweep down the chain, link by link, sweeps_per_update times.
  const Eigen::VectorXd q_before = q_;
  std::vector<PaperLinkMatch> matches(impl_->links.size());
  bool all_converged = true;
  for (int sweep = 0; sweep < config_.sweeps_per_update; ++sweep) {
    for (size_t i = 0; i < impl_->links.size(); ++i) {
      const bool converged =
          Impl::MatchLink(robot_, config_, impl_->links[i], targets, q_, matches[i], r.iterations);
      all_converged = all_converged && converged;
    }
  }

  // Fitness at the final estimate.
  const LinkPoses T_final = ForwardKinematics(robot_, q_);
  int model_points = 0;
  double sum_sq = 0;
  for (size_t i = 0; i < impl_->links.size(); ++i) {
    const Impl::LinkModel& m = impl_->links[i];
    const Eigen::Isometry3f T = T_final[m.link].cast<float>();
    Cloud::Ptr target;
    Tree::Ptr tree;
    targets.For(m, T, target, tree);
    const Fit f = target->empty() ? Fit{} : Inliers(*m.cloud, T, *tree, gate);
    matches[i].inliers = f.inliers;
    matches[i].residual_m = f.inliers > 0 ? std::sqrt(f.sum_sq / f.inliers) : 0.0;
    r.inliers += f.inliers;
    sum_sq += f.sum_sq;
    model_points += matches[i].model_points;
  }
  r.residual_m = r.inliers > 0 ? std::sqrt(sum_sq / r.inliers) : 0.0;
  r.converged = all_converged;
  const double inlier_fraction =
      model_points > 0 ? static_cast<double>(r.inliers) / model_points : 0.0;
  r.lost = inlier_fraction < config_.lost_min_inlier_fraction || r.inliers == 0;
  if (r.lost) q_ = q_before;  // hold the last good estimate
  r.q = q_;
  last_links_ = std::move(matches);
  r.time_ms = elapsed_ms();
  return r;
}

}  // namespace armsight::tracker
