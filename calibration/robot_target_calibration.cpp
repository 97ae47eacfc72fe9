#include "calibration/robot_target_calibration.hpp"

#include "robots/kinematics.hpp"
#include "robots/link_cloud.hpp"
#include "calibration/camera_frame_points.hpp"

#include "config/check.hpp"

#include <nanoflann.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace armsight::calibration {

namespace {

template <typename T>
[[noreturn]] void Fail(const std::string& field, const std::string& expected, T got) {
  std::ostringstream s;
  s << got;
  config::Check("robot_target.").Fail(field, expected, s.str());
}

bool Positive(double v) { return v > 0 && std::isfinite(v); }

struct PointsAdaptor {
  const std::vector<Eigen::Vector3d>* points = nullptr;
  size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(size_t i, size_t d) const {
    return (*points)[i][static_cast<Eigen::Index>(d)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                        PointsAdaptor, 3, std::uint32_t>;

/// One view: the robot's surface posed at its q (world frame) and the frame's points (camera
/// frame).
struct View {
  std::vector<Eigen::Vector3d> model_points, model_normals;
  PointsAdaptor adaptor;
  std::unique_ptr<KdTree> tree;
  Eigen::AlignedBox3d box;
  std::vector<Eigen::Vector3d> data;
};

std::string Count(size_t n) { return std::to_string(n); }

}  // namespace

void RobotTargetConfig::ValidateOrThrow() const {
  if (pixel_stride < 1) Fail("pixel_stride", ">= 1", pixel_stride);
  if (!(min_depth_m >= 0) || !std::isfinite(min_depth_m)) Fail("min_depth_m", ">= 0", min_depth_m);
  if (!(max_depth_m > min_depth_m)) Fail("max_depth_m", "> min_depth_m", max_depth_m);
  if (!Positive(model_resolution_m)) Fail("model_resolution_m", "> 0", model_resolution_m);
  if (!std::isfinite(table_z_m)) Fail("table_z_m", "a finite number", table_z_m);
  if (!(table_clearance_m >= 0) || !std::isfinite(table_clearance_m))
    Fail("table_clearance_m", ">= 0", table_clearance_m);
  if (!Positive(max_correspondence_end_m))
    Fail("max_correspondence_end_m", "> 0", max_correspondence_end_m);
  if (!(max_correspondence_start_m >= max_correspondence_end_m) ||
      !std::isfinite(max_correspondence_start_m)) {
    Fail("max_correspondence_start_m", ">= max_correspondence_end_m", max_correspondence_start_m);
  }
  if (!(gate_shrink > 0 && gate_shrink <= 1)) Fail("gate_shrink", "in (0, 1]", gate_shrink);
  if (!(depth_sigma_1m_m >= 0) || !std::isfinite(depth_sigma_1m_m))
    Fail("depth_sigma_1m_m", ">= 0", depth_sigma_1m_m);
  if (!std::isfinite(depth_sigma_exponent))
    Fail("depth_sigma_exponent", "a finite number", depth_sigma_exponent);
  if (!Positive(model_sigma_m)) Fail("model_sigma_m", "> 0", model_sigma_m);
  if (!Positive(huber_sigmas)) Fail("huber_sigmas", "> 0", huber_sigmas);
  if (max_iterations < 1) Fail("max_iterations", ">= 1", max_iterations);
  if (!Positive(convergence_m)) Fail("convergence_m", "> 0", convergence_m);
  if (!(min_inlier_fraction >= 0 && min_inlier_fraction <= 1))
    Fail("min_inlier_fraction", "in [0, 1]", min_inlier_fraction);
  if (min_correspondences < 6) Fail("min_correspondences", ">= 6", min_correspondences);
}

std::vector<SurfaceCloud> SampleRobotLinkClouds(const RobotModel& robot, double resolution_m) {
  LinkCloudOptions options;
  options.resolution = resolution_m;
  options.ValidateOrThrow();
  std::vector<SurfaceCloud> clouds(robot.links.size());
  for (size_t l = 0; l < robot.links.size(); ++l) {
    if (!robot.links[l].visual.empty()) clouds[l] = SampleLinkCloud(robot.links[l].visual, options);
  }
  return clouds;
}

RobotTargetResult CalibrateFromRobot(const RobotModel& robot,
                                     const std::vector<RobotTargetView>& views,
                                     const Eigen::Isometry3d& T_world_camera_initial,
                                     const RobotTargetConfig& config) {
  config.ValidateOrThrow();
  return CalibrateFromRobot(robot, SampleRobotLinkClouds(robot, config.model_resolution_m), views,
                            T_world_camera_initial, config);
}

// Long (over ~80 lines) on purpose: one damped Gauss–Newton loop over all views (associate, normal
// equations, step, accept); its steps share the views' posed clouds and the running pose, as
// ArticulatedSolver's did before it was split.
RobotTargetResult CalibrateFromRobot(const RobotModel& robot,
                                     const std::vector<SurfaceCloud>& link_clouds,
                                     const std::vector<RobotTargetView>& views,
                                     const Eigen::Isometry3d& T_world_camera_initial,
                                     const RobotTargetConfig& config) {
  config.ValidateOrThrow();
  if (views.empty())
    throw std::invalid_argument("robot_target.views: expected at least one view, got 0");
  if (link_clouds.size() != robot.links.size()) {
    throw std::invalid_argument("robot_target.link_clouds: expected one per link (" +
                                Count(robot.links.size()) + "), got " + Count(link_clouds.size()));
  }
  for (const RobotTargetView& v : views) CheckJointVector(robot, v.second);

  RobotTargetResult result;
  result.T_world_camera = T_world_camera_initial;
  result.view_inliers.assign(views.size(), 0);

  std::vector<std::unique_ptr<View>> posed;
  for (const RobotTargetView& v : views) {
    auto view = std::make_unique<View>();
    const LinkPoses T_world_link = ForwardKinematics(robot, v.second);
    for (size_t l = 0; l < link_clouds.size(); ++l) {
      for (size_t i = 0; i < link_clouds[l].size(); ++i) {
        view->model_points.push_back(T_world_link[l] * link_clouds[l].points[i]);
        view->model_normals.push_back(T_world_link[l].linear() * link_clouds[l].normals[i]);
        view->box.extend(view->model_points.back());
      }
    }
    view->data =
        CameraFramePoints(v.first, config.pixel_stride, config.min_depth_m, config.max_depth_m);
    result.points += static_cast<int>(view->data.size());
    view->adaptor.points = &view->model_points;
    if (!view->model_points.empty()) {
      view->tree =
          std::make_unique<KdTree>(3, view->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    }
    posed.push_back(std::move(view));
  }
  if (!posed.front()->tree) {
    result.reason = "the robot model has no link geometry";
    return result;
  }

  // Robust point-to-plane ICP, Gauss-Newton over the camera pose. A data point p (camera frame)
  // is at x = T p in the world; its residual against its model point m with normal n is
  //   r = n . (x - m).
  // The update perturbs the pose on the left, in the world frame: T <- (R(w), v) T, so that
  //   x' = R(w) x + v ~ x + w x x + v,   dr/dv = n,   dr/dw = x x n.
  // Each iteration solves the Huber-weighted normal equations (sum w J J^T) delta = -sum w J r
  // with J = (n, x x n) and delta = (v, w). Correspondences are re-found every iteration: the
  // nearest model point within the gate whose normal faces the current camera centre (the
  // camera cannot see back faces; on thin parts the back face would otherwise be the nearest).
  Eigen::Isometry3d T = T_world_camera_initial, T_1ago = T, T_2ago = T;
  double gate = config.max_correspondence_start_m;
  const double table_top = config.table_z_m + config.table_clearance_m;
  constexpr size_t kNeighbours = 4;
  const double model_var = config.model_sigma_m * config.model_sigma_m;
  for (int it = 0; it < config.max_iterations; ++it) {
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    const Eigen::Vector3d centre = T.translation();
    const Eigen::Vector3d axis = T.linear().col(2);  // optical axis, world
    int count = 0, candidates = 0;
    double ss = 0;
    for (size_t vi = 0; vi < posed.size(); ++vi) {
      View& view = *posed[vi];
      int view_count = 0;
      for (const Eigen::Vector3d& p : view.data) {
        const Eigen::Vector3d x = T * p;
        if (x.z() < table_top) continue;                    // the table
        if (view.box.exteriorDistance(x) > gate) continue;  // far from the robot
        ++candidates;
        std::uint32_t idx[kNeighbours];
        double d2[kNeighbours];
        const size_t found = view.tree->knnSearch(x.data(), kNeighbours, idx, d2);
        for (size_t k = 0; k < found; ++k) {
          if (d2[k] > gate * gate) break;
          const Eigen::Vector3d& m = view.model_points[idx[k]];
          const Eigen::Vector3d& n = view.model_normals[idx[k]];
          if (n.dot(centre - m) <= 0) continue;  // back face
          const double r = n.dot(x - m);
          // Residual sigma from the noise model, at the model point's depth (not the measured
          // one: weights must not correlate with the noise).
          const Eigen::Vector3d ray = m - centre;
          const double z = std::max(ray.dot(axis), 1e-3);
          const double sigma_z = config.depth_sigma_1m_m * std::pow(z, config.depth_sigma_exponent);
          const double cos_theta = n.dot(ray) / ray.norm();
          const double var = sigma_z * sigma_z * cos_theta * cos_theta + model_var;
          const double u = std::abs(r) / std::sqrt(var);
          const double w = (u <= config.huber_sigmas ? 1.0 : config.huber_sigmas / u) / var;
          Eigen::Matrix<double, 6, 1> J;
          J << n, x.cross(n);
          H.selfadjointView<Eigen::Upper>().rankUpdate(J, w);
          g += w * r * J;
          ss += r * r;
          ++view_count;
          break;
        }
      }
      result.view_inliers[vi] = view_count;
      count += view_count;
    }
    result.iterations = it + 1;
    result.inliers = count;
    result.rms_residual_m = count ? std::sqrt(ss / count) : 0;
    result.final_gate_m = gate;
    result.inlier_fraction = candidates ? static_cast<double>(count) / candidates : 0;
    if (count < config.min_correspondences) {
      result.reason =
          "only " + Count(static_cast<size_t>(count)) + " of " +
          Count(static_cast<size_t>(result.points)) + " points matched the robot model within " +
          std::to_string(gate) +
          " m (min_correspondences = " + Count(static_cast<size_t>(config.min_correspondences)) +
          ")";
      result.T_world_camera = T;
      return result;
    }
    const Eigen::Matrix<double, 6, 6> Hs = H.selfadjointView<Eigen::Upper>();
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(Hs);
    const Eigen::Matrix<double, 6, 1> delta = -ldlt.solve(g);
    {
      // Covariance of (v, w) = H^-1; the camera centre c moves by v + w x c = A (v, w).
      const Eigen::Matrix<double, 6, 6> cov = ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
      Eigen::Matrix<double, 3, 6> A;
      const Eigen::Vector3d& c = centre;
      A << Eigen::Matrix3d::Identity(),
          (Eigen::Matrix3d() << 0, c.z(), -c.y(), -c.z(), 0, c.x(), c.y(), -c.x(), 0).finished();
      const Eigen::Matrix3d cov_c = A * cov * A.transpose();
      const Eigen::Matrix3d cov_w = cov.bottomRightCorner<3, 3>();
      result.position_std_m = std::sqrt(
          std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov_c).eigenvalues()[2]));
      result.rotation_std_rad = std::sqrt(
          std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov_w).eigenvalues()[2]));
    }
    if (!delta.allFinite()) {
      result.reason = "degenerate normal equations (the views do not constrain all six DoF)";
      result.T_world_camera = T;
      return result;
    }
    const Eigen::Vector3d v = delta.head<3>(), w = delta.tail<3>();
    const double angle = w.norm();
    const Eigen::Matrix3d R = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                        : Eigen::Matrix3d::Identity();
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.linear() = R;
    step.translation() = v;
    T = step * T;
    T.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
    result.T_world_camera = T;
    // Converged: a negligible step, or back where it was two steps ago (the correspondences
    // flip between two sets, and the pose between two poses a few um apart).
    const Eigen::Isometry3d back = T_2ago.inverse() * T;
    const bool cycling =
        it >= 2 &&
        back.translation().norm() + Eigen::AngleAxisd(back.linear()).angle() < config.convergence_m;
    T_2ago = T_1ago;
    T_1ago = T;
    if (gate <= config.max_correspondence_end_m &&
        (v.norm() + angle < config.convergence_m || cycling)) {
      if (result.inlier_fraction < config.min_inlier_fraction) {
        std::ostringstream why;
        why.precision(3);
        why << "a wrong local minimum: only " << 100 * result.inlier_fraction
            << " % of the points around the robot match the model (min_inlier_fraction = "
            << config.min_inlier_fraction << "); start closer, e.g. from CalibrateFromTablePlane";
        result.reason = why.str();
        return result;
      }
      result.converged = true;
      result.determined = DofMask::All();
      return result;
    }
    gate = std::max(config.max_correspondence_end_m, gate * config.gate_shrink);
  }
  result.reason =
      "not converged in " + Count(static_cast<size_t>(config.max_iterations)) + " iterations";
  return result;
}

}  // namespace armsight::calibration
