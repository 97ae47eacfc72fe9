#include "tracker/cloud_filters.hpp"

#include "tracker/tracker_fields.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace armsight::tracker {

void CloudFilterConfig::ValidateOrThrow(const std::string& prefix) const {
  config::Validate(*this, CloudFilterFields(), prefix);
  const config::Check c(prefix);
  c.InRange("outlier_k", outlier_k, config::Range::Closed(2, 1000));
  c.InRange("normal_k", normal_k, config::Range::Closed(3, 1000));
}

namespace {

struct Voxelised {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  std::vector<int> camera;
};

// Voxel centroids in a deterministic order (sorted by voxel key), each with the camera that saw
// the voxel's first point.
Voxelised Voxelise(const WorldCloud& in, double voxel) {
  Voxelised out;
  if (voxel <= 0) {
    for (size_t i = 0; i < in.size(); ++i) {
      out.cloud->push_back({in.points[i].x(), in.points[i].y(), in.points[i].z()});
      out.camera.push_back(in.camera[i]);
    }
    return out;
  }
  struct Acc {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    int camera = 0;
  };
  std::map<std::tuple<int, int, int>, Acc> cells;
  for (size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3f& p = in.points[i];
    const std::tuple<int, int, int> key{static_cast<int>(std::floor(p.x() / voxel)),
                                        static_cast<int>(std::floor(p.y() / voxel)),
                                        static_cast<int>(std::floor(p.z() / voxel))};
    Acc& a = cells[key];
    if (a.n == 0) a.camera = in.camera[i];
    a.sum += p.cast<double>();
    ++a.n;
  }
  for (const auto& [key, a] : cells) {
    const Eigen::Vector3d c = a.sum / a.n;
    out.cloud->push_back(pcl::PointXYZ(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                       static_cast<float>(c.z())));
    out.camera.push_back(a.camera);
  }
  return out;
}

}  // namespace

FilteredCloud FilterCloud(const WorldCloud& in, const CloudFilterConfig& config) {
  config.ValidateOrThrow();
  FilteredCloud out;
  Voxelised v = Voxelise(in, config.voxel_m);
  if (v.cloud->empty()) return out;

  if (config.outlier_removal && static_cast<int>(v.cloud->size()) > config.outlier_k) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(v.cloud);
    sor.setMeanK(config.outlier_k);
    sor.setStddevMulThresh(config.outlier_std);
    pcl::Indices kept;
    sor.filter(kept);
    Voxelised k;
    for (int i : kept) {
      k.cloud->push_back((*v.cloud)[i]);
      k.camera.push_back(v.camera[i]);
    }
    v = std::move(k);
  }
  if (config.mls && v.cloud->size() > 10) {
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    mls.setInputCloud(v.cloud);
    mls.setSearchMethod(tree);
    mls.setSearchRadius(config.mls_radius_m);
    mls.setPolynomialOrder(2);
    pcl::PointCloud<pcl::PointXYZ> smoothed;
    mls.process(smoothed);
    // MLS projects each input point (no up-sampling), keeping the order: cameras carry over.
    if (smoothed.size() == v.cloud->size()) *v.cloud = smoothed;
  }
  for (const auto& p : *v.cloud) out.points.emplace_back(p.x, p.y, p.z);
  if (!config.normals || v.cloud->size() < static_cast<size_t>(config.normal_k)) {
    if (config.normals) out.points.clear();  // too few points for normals: nothing usable
    return out;
  }
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  ne.setInputCloud(v.cloud);
  ne.setSearchMethod(tree);
  ne.setKSearch(config.normal_k);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  out.points.clear();
  for (size_t i = 0; i < v.cloud->size(); ++i) {
    Eigen::Vector3f n = normals[i].getNormalVector3fMap();
    if (!n.allFinite() || n.norm() < 0.5f) continue;  // degenerate neighbourhood
    const Eigen::Vector3f p = (*v.cloud)[i].getVector3fMap();
    const Eigen::Vector3f to_camera = in.camera_centres[v.camera[i]] - p;
    if (n.dot(to_camera) < 0) n = -n;
    out.points.push_back(p);
    out.normals.push_back(n.normalized());
  }
  return out;
}

}  // namespace armsight::tracker
