#pragma once
/// @file The PCL steps of preprocessing: voxel downsampling, statistical outlier removal, normal
/// estimation, optional moving-least-squares smoothing (the paper tried it). PCL stays inside
/// cloud_filters.cpp; this header is plain Eigen.

#include "tracker/back_projection.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace armsight::tracker {

struct CloudFilterConfig {
  /** Voxel size, m; 0 = no downsampling. Each voxel keeps the centroid of its points. @pre >= 0 */
  double voxel_m = 0.004;
  /** Statistical outlier removal (PCL StatisticalOutlierRemoval): drop points whose mean
      distance to their k neighbours is more than outlier_std standard deviations above the
      mean. */
  bool outlier_removal = true;
  int outlier_k = 12;        ///< @pre >= 2
  double outlier_std = 2.0;  ///< @pre > 0
  /** Moving least squares smoothing (PCL MovingLeastSquares), radius m. The paper reports it
      did not help with R200 data. */
  bool mls = false;
  double mls_radius_m = 0.012;  ///< @pre > 0
  /** Normals from the k nearest neighbours (PCL NormalEstimation), oriented towards the camera
      that saw the point. */
  bool normals = true;
  int normal_k = 16;  ///< @pre >= 3
  /// Throws config::ConfigError naming the field ("paper.voxel_m: expected >= 0, got -1").
  void ValidateOrThrow(const std::string& prefix = "filter.") const;
};

struct FilteredCloud {
  std::vector<Eigen::Vector3f> points;   ///< m, world frame
  std::vector<Eigen::Vector3f> normals;  ///< unit, towards the observing camera (empty when off)
  size_t size() const { return points.size(); }
};

/// Runs the enabled steps in the order voxel, outliers, MLS, normals. Deterministic.
FilteredCloud FilterCloud(const WorldCloud& cloud, const CloudFilterConfig& config);

}  // namespace armsight::tracker
