#include "sim/sensors/cramer_rao.hpp"

#include "robots/kinematics.hpp"
#include "sim/render/scene.hpp"
#include "sim/sensors/sensor_noise_models.hpp"
#include "sim/sensors/sensor_noise_util.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace armsight::sim {

double PixelDepthSigma(const SensorModel& s, double focal_px, double z, double range, double theta,
                       double albedo) {
  switch (s.type) {
    case SensorType::kIdeal:
      return 0;
    case SensorType::kStructuredLight: {
      const StructuredLightParams& p = s.structured_light;
      const double f = p.focal_px > 0 ? p.focal_px : focal_px;
      const double fB = f * p.baseline_m;
      const double q2_12 = p.subpixel_step_px * p.subpixel_step_px / 12.0;
      // The output's disparity variance: the published sigma once it exceeds the quantisation's
      // (the model adds sigma^2 - q^2/12 before quantising), else the quantisation's alone.
      double var_d = q2_12;
      if (p.noise) {
        const double sigma_d = (p.noise_model == StructuredLightNoise::kDisparity
                                    ? p.disparity_sigma_px
                                    : NguyenAxialSigma(p, z, theta) * fB / (z * z)) *
                               p.noise_scale;
        var_d = std::max(var_d, sigma_d * sigma_d);
      }
      return z * z * std::sqrt(var_d) / fB;  // sigma_z = z^2 sigma_d / (f B)
    }
    case SensorType::kTof: {
      const TofParams& p = s.tof;
      if (!p.noise) return 0;
      return TofSigma(p, z, range, theta, albedo * std::cos(theta) / (range * range));
    }
  }
  return 0;
}

double PixelReturnProbability(const SensorModel& s, double theta, double albedo) {
  if (s.type != SensorType::kStructuredLight) return 1;
  const StructuredLightParams& p = s.structured_light;
  double w = 1;
  if (p.oblique_dropout) w *= 1 - ObliqueDropProbability(p, theta);
  if (p.albedo_dropout) w *= 1 - AlbedoDropProbability(p, albedo);
  return w;
}

namespace {

// sigma_j^2 = e_j^T F^+ e_j when e_j lies in F's range; infinite when it has a component in its
// null space (the joint alone is not observable, e.g. a bare flange's roll).
Eigen::VectorXd BoundOf(const Eigen::MatrixXd& fisher) {
  const Eigen::Index dof = fisher.rows();
  Eigen::VectorXd sigma = Eigen::VectorXd::Constant(dof, std::numeric_limits<double>::infinity());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(fisher);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double tol = 1e-10 * std::max(lambda.maxCoeff(), 0.0);
  if (!(lambda.maxCoeff() > 0)) return sigma;
  for (Eigen::Index j = 0; j < dof; ++j) {
    double var = 0, in_null = 0;
    for (Eigen::Index k = 0; k < dof; ++k) {
      const double vjk = eig.eigenvectors()(j, k);
      if (lambda(k) > tol) {
        var += vjk * vjk / lambda(k);
      } else {
        in_null += vjk * vjk;
      }
    }
    if (in_null < 1e-6) sigma(j) = std::sqrt(var);
  }
  return sigma;
}

}  // namespace

JointBound JointCramerRao(const RobotModel& robot, const Eigen::VectorXd& q,
                          const Eigen::Isometry3d& T_world_base,
                          const std::vector<BoundView>& views) {
  const int dof = robot.dof();
  if (q.size() != dof)
    throw std::invalid_argument("JointCramerRao: q has " + std::to_string(q.size()) +
                                " values, the robot " + std::to_string(dof) + " joints");
  const LinkPoses poses = ForwardKinematics(robot, q);
  JointBound b;
  b.fisher = Eigen::MatrixXd::Zero(dof, dof);
  Eigen::MatrixXd fisher_returned = Eigen::MatrixXd::Zero(dof, dof);
  bool any_returned = false;
  const int links = static_cast<int>(robot.links.size());
  for (const BoundView& bv : views) {
    if (bv.truth == nullptr || bv.sensor == nullptr)
      throw std::invalid_argument("JointCramerRao: a view without its truth or sensor");
    const DepthView& v = *bv.truth;
    if (bv.returned != nullptr && bv.returned->size() != v.depth.size()) {
      throw std::invalid_argument("JointCramerRao: a view's returned depth has " +
                                  std::to_string(bv.returned->size()) + " pixels, its truth " +
                                  std::to_string(v.depth.size()));
    }
    any_returned = any_returned || bv.returned != nullptr;
    const detail::PixelRays rays(v.intrinsics);
    const Eigen::Isometry3d T_base_camera = T_world_base.inverse() * v.T_world_camera;
    const Eigen::Matrix3d R = T_base_camera.rotation();
    const double focal = v.intrinsics.fx;
    for (int y = 0; y < v.height(); ++y) {
      for (int x = 0; x < v.width(); ++x) {
        const size_t i = v.Index(x, y);
        const int link = static_cast<int>(v.label[i]) - kFirstLinkLabel;
        if (!(v.depth[i] > 0) || v.label[i] >= kFirstObstacleLabel || link < 0 || link >= links)
          continue;
        const Eigen::Vector3d d = rays.Ray(x, y);  // z = 1
        const Eigen::Vector3d n = v.normal[i].cast<double>();
        const double z = v.depth[i];
        const double nd = n.dot(d);
        if (std::abs(nd) < 1e-9) continue;  // grazing: no depth to speak of
        const double cos_theta = std::min(1.0, std::abs(nd) / d.norm());
        const double theta = std::acos(cos_theta);
        const double sigma =
            PixelDepthSigma(*bv.sensor, focal, z, z * d.norm(), theta, v.albedo[i]);
        const double w = PixelReturnProbability(*bv.sensor, theta, v.albedo[i]);
        const bool returned = bv.returned != nullptr && (*bv.returned)[i] > 0;  // false for NaN
        if (!(w > 0) && !returned) continue;
        if (w > 0) ++b.pixels;
        if (returned) ++b.pixels_returned;
        if (!(sigma > 0)) {
          b.noise_free = true;
          continue;
        }
        const Eigen::Vector3d p_base = T_base_camera * (z * d);
        const Eigen::Matrix3Xd J = PointJacobian(robot, poses, link, p_base);
        const Eigen::RowVectorXd g = (R * n).transpose() * J / nd;  // (1): n, d in the base frame
        if (w > 0) b.fisher.noalias() += (w / (sigma * sigma)) * g.transpose() * g;
        if (returned) fisher_returned.noalias() += (1 / (sigma * sigma)) * g.transpose() * g;
      }
    }
  }
  if (b.noise_free) {
    b.sigma = Eigen::VectorXd::Zero(dof);
    if (any_returned) b.sigma_returned = Eigen::VectorXd::Zero(dof);
    return b;
  }
  b.sigma = BoundOf(b.fisher);
  if (any_returned) b.sigma_returned = BoundOf(fisher_returned);
  return b;
}

}  // namespace armsight::sim
