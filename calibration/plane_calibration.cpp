// The reference paper's plane calibration (Sec. IV, Eq. (7)). The only PCL user among the
// calibration sources (RANSAC: pcl::SACSegmentation with SACMODEL_PLANE).
#include "calibration/plane_calibration.hpp"

#include "calibration/camera_frame_points.hpp"

#include "config/check.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace armsight::calibration {

namespace {

template <typename T>
[[noreturn]] void Fail(const std::string& field, const std::string& expected, T got) {
  std::ostringstream s;
  s << got;
  config::Check("plane_calibration.").Fail(field, expected, s.str());
}

std::string Num(double v, int precision = 3) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

constexpr double kDeg = 180.0 / M_PI;

/// Weighted total least squares plane through `points` (n unit, n . p + d = 0).
Eigen::Vector4d FitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& w) {
  double sw = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    sw += w[i];
    c += w[i] * points[i];
  }
  c /= sw;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d q = points[i] - c;
    C += w[i] * q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const Eigen::Vector3d n = es.eigenvectors().col(0);  // smallest eigenvalue
  return {n.x(), n.y(), n.z(), -n.dot(c)};
}

/// Orients the plane so that the camera (the origin) is on the side its normal points to.
Eigen::Vector4d TowardsCamera(Eigen::Vector4d p) {
  p /= p.head<3>().norm();
  return p[3] < 0 ? Eigen::Vector4d(-p) : p;
}

/// Iteratively reweighted refinement of the RANSAC plane on the points within `band` of the
/// current plane (re-selected every iteration), Tukey biweights with a robust (MAD) scale.
/// `inverse_depth`: a plane n . p + d = 0 seen along the ray (x, y, 1) z has
///   1 / z = a x + b y + c,   (a, b, c) = -n / d,
/// linear in the normalised image coordinates, and stereo / structured-light noise is Gaussian
/// in disparity ~ 1 / z with one sigma for all pixels: ordinary least squares there is the
/// maximum-likelihood plane. (Orthogonal distances would treat the noise as perpendicular to the
/// table; it is along the rays, oblique to it, and grows as z^2: biased.) Otherwise: total least
/// squares of the orthogonal distances (ToF-like noise). Returns the number of iterations.
int RefinePlane(const std::vector<Eigen::Vector3d>& all, double band, bool inverse_depth,
                Eigen::Vector4d& plane) {
  std::vector<Eigen::Vector3d> points, sel;
  std::vector<double> s, w;
  int it = 0;
  for (; it < 30; ++it) {
    points.clear();
    for (const Eigen::Vector3d& p : all) {
      if (std::abs(plane.head<3>().dot(p) + plane[3]) < band) points.push_back(p);
    }
    if (points.size() < 3) break;
    const Eigen::Vector3d abc = -plane.head<3>() / plane[3];
    s.clear();
    for (const Eigen::Vector3d& p : points) {
      s.push_back(inverse_depth ? 1.0 / p.z() - abc.dot(p / p.z())
                                : plane.head<3>().dot(p) + plane[3]);
    }
    std::vector<double> a(s.size());
    std::transform(s.begin(), s.end(), a.begin(), [](double v) { return std::abs(v); });
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    // The table is most of the band, so the median residual is its noise. Floor (ideal frames):
    // 1 mm, or 1e-3 / m in inverse depth (1 mm at 1 m).
    const double c = std::max(4.685 * 1.4826 * a[a.size() / 2], 1e-3);
    Eigen::Vector4d next;
    if (inverse_depth) {
      Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
      Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
      int used = 0;
      for (size_t i = 0; i < points.size(); ++i) {
        const double u = s[i] / c;
        if (std::abs(u) >= 1) continue;
        const double wi = (1 - u * u) * (1 - u * u);
        const Eigen::Vector3d ray = points[i] / points[i].z();
        AtA += wi * ray * ray.transpose();
        Atb += wi * ray / points[i].z();
        ++used;
      }
      if (used < 3) break;
      const Eigen::Vector3d fit = AtA.ldlt().solve(Atb);
      if (!fit.allFinite() || fit.norm() == 0) break;
      next = TowardsCamera(Eigen::Vector4d(fit.x(), fit.y(), fit.z(), -1.0));  // abc . p - 1 = 0
    } else {
      sel.clear();
      w.clear();
      for (size_t i = 0; i < points.size(); ++i) {
        const double u = s[i] / c;
        if (std::abs(u) >= 1) continue;
        sel.push_back(points[i]);
        w.push_back((1 - u * u) * (1 - u * u));
      }
      if (sel.size() < 3) break;
      next = TowardsCamera(FitPlane(sel, w));
    }
    const bool done = (next - plane).norm() < 1e-10;
    plane = next;
    if (done) {
      ++it;
      break;
    }
  }
  return it;
}

}  // namespace

void PlaneCalibrationConfig::ValidateOrThrow() const {
  if (pixel_stride < 1) Fail("pixel_stride", ">= 1", pixel_stride);
  if (!(min_depth_m >= 0) || !std::isfinite(min_depth_m)) Fail("min_depth_m", ">= 0", min_depth_m);
  if (!(max_depth_m > min_depth_m))
    Fail("max_depth_m", "> min_depth_m (" + Num(min_depth_m) + ")", max_depth_m);
  if (!(ransac_distance_m > 0) || !std::isfinite(ransac_distance_m))
    Fail("ransac_distance_m", "> 0", ransac_distance_m);
  if (ransac_iterations < 1) Fail("ransac_iterations", ">= 1", ransac_iterations);
  if (!(refine_scale_m >= 0) || !std::isfinite(refine_scale_m))
    Fail("refine_scale_m", ">= 0", refine_scale_m);
  if (min_inliers < 3) Fail("min_inliers", ">= 3", min_inliers);
  if (!(max_normal_deviation_rad > 0 && max_normal_deviation_rad <= M_PI / 2)) {
    Fail("max_normal_deviation_rad", "in (0, pi/2]", max_normal_deviation_rad);
  }
  if (!(max_height_deviation_m > 0) || !std::isfinite(max_height_deviation_m)) {
    Fail("max_height_deviation_m", "> 0", max_height_deviation_m);
  }
  if (max_planes < 1) Fail("max_planes", ">= 1", max_planes);
  if (!std::isfinite(table_z_m)) Fail("table_z_m", "a finite number", table_z_m);
}

// Long (over ~80 lines) on purpose: the paper's method in its order (points, RANSAC plane, refit,
// roll/pitch/height), with its reasons for not converging at each step.
PlaneCalibrationResult CalibrateFromTablePlane(const tracker::DepthFrame& frame,
                                               const Eigen::Isometry3d& T_world_camera_nominal,
                                               const PlaneCalibrationConfig& config) {
  config.ValidateOrThrow();
  PlaneCalibrationResult result;
  result.T_world_camera = T_world_camera_nominal;
  if (!FrameIsWellFormed(frame)) {
    result.reason = "frame '" + frame.camera + "': " + std::to_string(frame.depth.size()) +
                    " depth values for a " + std::to_string(frame.intrinsics.width) + " x " +
                    std::to_string(frame.intrinsics.height) + " image";
    return result;
  }
  std::vector<Eigen::Vector3d> points =
      CameraFramePoints(frame, config.pixel_stride, config.min_depth_m, config.max_depth_m);
  result.points = static_cast<int>(points.size());
  if (result.points < config.min_inliers) {
    result.reason = "only " + std::to_string(result.points) +
                    " valid depth points (min_inliers = " + std::to_string(config.min_inliers) +
                    ")";
    return result;
  }

  // The nominal pose's expectations: world up in the camera frame, and the camera's height.
  const Eigen::Vector3d up_nominal =
      T_world_camera_nominal.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double height_nominal = T_world_camera_nominal.translation().z() - config.table_z_m;

  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(config.ransac_distance_m);
  seg.setMaxIterations(config.ransac_iterations);

  std::string rejected;
  while (result.planes_tried < config.max_planes &&
         static_cast<int>(points.size()) >= config.min_inliers) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->reserve(points.size());
    for (const Eigen::Vector3d& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    seg.setInputCloud(cloud);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    seg.segment(inliers, coefficients);
    ++result.planes_tried;
    const int n_in = static_cast<int>(inliers.indices.size());
    if (n_in < config.min_inliers || coefficients.values.size() != 4) {
      rejected += (rejected.empty() ? "" : "; ") + std::string("largest remaining plane has ") +
                  std::to_string(n_in) +
                  " points (min_inliers = " + std::to_string(config.min_inliers) + ")";
      break;
    }
    Eigen::Vector4d plane =
        TowardsCamera(Eigen::Vector4d(coefficients.values[0], coefficients.values[1],
                                      coefficients.values[2], coefficients.values[3]));
    // The table's checks use the RANSAC plane (refining first could let a wrong plane drift).
    const double deviation = std::acos(std::clamp(plane.head<3>().dot(up_nominal), -1.0, 1.0));
    const std::string which =
        "plane " + std::to_string(result.planes_tried) + " (" + std::to_string(n_in) + " points)";
    std::string why;
    if (deviation > config.max_normal_deviation_rad) {
      why = which + ": normal " + Num(deviation * kDeg) +
            " deg from the nominal up (max_normal_deviation_rad = " +
            Num(config.max_normal_deviation_rad * kDeg) + " deg)";
    } else if (std::abs(plane[3] - height_nominal) > config.max_height_deviation_m) {
      why = which + ": " + Num(plane[3] - height_nominal) +
            " m from the nominal table height (max_height_deviation_m = " +
            Num(config.max_height_deviation_m) + ")";
    }
    if (!why.empty()) {
      rejected += (rejected.empty() ? "" : "; ") + why;
      std::vector<char> drop(points.size(), 0);
      for (int i : inliers.indices) drop[static_cast<size_t>(i)] = 1;
      std::vector<Eigen::Vector3d> rest;
      for (size_t i = 0; i < points.size(); ++i)
        if (!drop[i]) rest.push_back(points[i]);
      points.swap(rest);
      continue;
    }

    if (config.refine_scale_m > 0) {
      result.refine_iterations =
          RefinePlane(points, config.refine_scale_m, config.inverse_depth_fit, plane);
    }
    // Inliers and residual of the final plane.
    double ss = 0;
    int count = 0;
    for (const Eigen::Vector3d& p : points) {
      const double r = plane.head<3>().dot(p) + plane[3];
      if (std::abs(r) < config.ransac_distance_m) {
        ss += r * r;
        ++count;
      }
    }
    result.inliers = count;
    result.rms_residual_m = count ? std::sqrt(ss / count) : 0;
    result.plane_camera = plane;
    result.height_m = plane[3];

    // Eq. (7): cos(phi) = n1 . n2 / (|n1| |n2|) with n1 the table normal (world up, in the camera
    // frame) and n2 the normal of the image plane, the optical axis (0, 0, 1). The optical axis is
    // phi - pi/2 below the horizon: the pitch. The roll follows from the same normal's components
    // along the image axes (the dihedral angles with the x and y axes): in the camera body frame
    // (x forward, y left, z up) up = (-sin pitch, sin roll cos pitch, cos roll cos pitch).
    const Eigen::Vector3d n = plane.head<3>();
    result.dihedral_angle_rad = std::acos(std::clamp(n.dot(Eigen::Vector3d::UnitZ()), -1.0, 1.0));
    const double pitch = result.dihedral_angle_rad - M_PI / 2;
    const double roll = std::atan2(-n.x(), -n.y());  // up_body.y = -n.x, up_body.z = -n.y
    const Eigen::Vector3d rpy_nominal = CameraRollPitchYaw(T_world_camera_nominal);
    Eigen::Vector3d xyz = T_world_camera_nominal.translation();
    xyz.z() = config.table_z_m + result.height_m;
    result.T_world_camera = CameraPoseFromXyzRpy(xyz, {roll, pitch, rpy_nominal.z()});
    result.determined.z = result.determined.roll = result.determined.pitch = true;
    result.converged = true;
    return result;
  }
  if (rejected.empty()) {
    rejected = "only " + std::to_string(points.size()) +
               " points left (min_inliers = " + std::to_string(config.min_inliers) + ")";
  }
  result.reason = "no table plane found: " + rejected;
  return result;
}

}  // namespace armsight::calibration
