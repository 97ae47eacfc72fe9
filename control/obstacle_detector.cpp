#include "control/obstacle_detector.hpp"

#include "config/check.hpp"
#include "robots/kinematics.hpp"
#include "robots/link_cloud.hpp"
#include "tracker/back_projection.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace armsight::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Spacing of the link surface samples, m (SampleLinkCloud's voxel).
constexpr double kLinkResolution = 0.015;

struct PointsAdaptor {
  const std::vector<Eigen::Vector3d>* pts;
  size_t kdtree_get_point_count() const { return pts->size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*pts)[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                        PointsAdaptor, 3>;

using VoxelKey = std::array<std::int32_t, 3>;

VoxelKey KeyOf(const Eigen::Vector3d& p, double voxel) {
  return {static_cast<std::int32_t>(std::floor(p.x() / voxel)),
          static_cast<std::int32_t>(std::floor(p.y() / voxel)),
          static_cast<std::int32_t>(std::floor(p.z() / voxel))};
}

void CheckKnownObject(const KnownObject& o, size_t i) {
  const config::Check c("known_objects[" + std::to_string(i) + "] (" + o.name + ").");
  if (!o.T_base_object.matrix().allFinite())
    c.Fail("T_base_object", "a finite pose", "a non-finite one");
  switch (o.shape) {
    case KnownObject::Shape::kBox:
      for (int a = 0; a < 3; ++a)
        c.Require(o.size[a] > 0 && std::isfinite(o.size[a]), "size", "finite edges > 0", o.size[a]);
      return;
    case KnownObject::Shape::kCylinder:
      c.Require(o.length > 0 && std::isfinite(o.length), "length", "> 0", o.length);
      break;
    case KnownObject::Shape::kCapsule:
      c.Require(o.length >= 0 && std::isfinite(o.length), "length", ">= 0", o.length);
      break;
    case KnownObject::Shape::kSphere:
      break;
  }
  c.Require(o.radius > 0 && std::isfinite(o.radius), "radius", "> 0", o.radius);
}

}  // namespace

double KnownObject::SignedDistance(const Eigen::Vector3d& p_base) const {
  const Eigen::Vector3d p = T_base_object.inverse(Eigen::Isometry) * p_base;
  switch (shape) {
    case Shape::kBox: {
      // Distance to the box of half-edges h: outside part |max(|p| - h, 0)| plus, inside, the
      // (negative) largest of |p_i| - h_i (Quilez's exact box SDF).
      const Eigen::Vector3d d = p.cwiseAbs() - 0.5 * size;
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case Shape::kCylinder: {
      // The same in the (radial, axial) half-plane.
      const Eigen::Vector2d d(p.head<2>().norm() - radius, std::abs(p.z()) - 0.5 * length);
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case Shape::kSphere:
      return p.norm() - radius;
    case Shape::kCapsule: {
      // Distance to the axis segment z in [-length/2, length/2], less the radius.
      const double z = std::clamp(p.z(), -0.5 * length, 0.5 * length);
      return (p - Eigen::Vector3d(0, 0, z)).norm() - radius;
    }
  }
  return kInf;
}

/// One link's surface samples (link frame), a k-d tree over them and their bounding sphere.
struct ObstacleDetector::LinkIndex {
  int link = -1;
  PointsAdaptor adaptor;
  Tree tree;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< link frame
  double radius = 0;                                 ///< every sample is within this of centre

  LinkIndex(int l, const std::vector<Eigen::Vector3d>& pts)
      : link(l), adaptor{&pts}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& p : pts) box.extend(p);
    centre = box.center();
    for (const Eigen::Vector3d& p : pts) radius = std::max(radius, (p - centre).norm());
  }
  /// Index of the sample nearest `p_link` and its squared distance.
  std::pair<size_t, double> Nearest(const Eigen::Vector3d& p_link) const {
    std::uint32_t i = 0;
    double d2 = kInf;
    tree.knnSearch(p_link.data(), 1, &i, &d2);
    return {i, d2};
  }
};

ObstacleDetector::ObstacleDetector(const RobotModel& model, std::vector<KnownObject> known,
                                   ObstacleConfig config)
    : model_(model), known_(std::move(known)), config_(std::move(config)) {
  config_.ValidateOrThrow();
  for (size_t i = 0; i < known_.size(); ++i) CheckKnownObject(known_[i], i);
  LinkCloudOptions options;
  options.resolution = kLinkResolution;
  options.view_subdivisions = 1;
  link_surfaces_.resize(model_.links.size());
  for (size_t l = 0; l < model_.links.size(); ++l) {
    if (model_.links[l].visual.empty()) continue;
    link_surfaces_[l] = SampleLinkCloud(model_.links[l].visual, options);
    if (link_surfaces_[l].size() == 0) continue;
    link_index_.push_back(
        std::make_unique<LinkIndex>(static_cast<int>(l), link_surfaces_[l].points));
  }
}

ObstacleDetector::~ObstacleDetector() = default;

/// One camera's coarse z-buffer of the posed robot (see Detect).
struct ObstacleDetector::ShadowMap {
  Eigen::Isometry3d T_camera_base = Eigen::Isometry3d::Identity();
  double fx = 0, fy = 0, cx = 0, cy = 0, cell = 1;
  int cols = 0, rows = 0;
  std::vector<float> depth;  ///< per cell: the nearest robot surface depth; +inf: no robot

  /// Whether the camera sees `p_base` in a robot cell at or behind the robot's surface, less
  /// `margin`.
  bool Shadowed(const Eigen::Vector3d& p_base, double margin) const {
    if (depth.empty()) return false;
    const Eigen::Vector3d x = T_camera_base * p_base;
    if (!(x.z() > 0)) return false;
    const double u = (fx * x.x() / x.z() + cx) / cell, v = (fy * x.y() / x.z() + cy) / cell;
    if (!(u >= 0 && v >= 0 && u < cols && v < rows)) return false;
    return x.z() >=
           depth[static_cast<size_t>(v) * static_cast<size_t>(cols) + static_cast<size_t>(u)] -
               margin;
  }
};

std::vector<ObstacleDetector::ShadowMap> ObstacleDetector::Shadows(
    const tracker::FrameSet& frames, const LinkPoses& T_base_link) const {
  std::vector<ShadowMap> maps(frames.frames.size());
  for (size_t c = 0; c < frames.frames.size(); ++c) {
    const tracker::DepthFrame& f = frames.frames[c];
    const CameraIntrinsics& K = f.intrinsics;
    if (K.width <= 0 || K.height <= 0 || !(K.fx > 0) || !(K.fy > 0)) continue;
    ShadowMap& m = maps[c];
    m.T_camera_base = f.T_world_camera.inverse(Eigen::Isometry);
    m.fx = K.fx;
    m.fy = K.fy;
    m.cx = K.cx;
    m.cy = K.cy;
    // Posed samples in the camera frame, and the nearest depth for the cell size: the samples'
    // spacing in pixels there, so that neighbouring samples fall in neighbouring cells.
    std::vector<Eigen::Vector3d> xs;
    double z_min = INFINITY;
    for (size_t l = 0; l < link_surfaces_.size(); ++l) {
      const Eigen::Isometry3d T = m.T_camera_base * T_base_link[l];
      for (const Eigen::Vector3d& p : link_surfaces_[l].points) {
        xs.push_back(T * p);
        if (xs.back().z() > 0) z_min = std::min(z_min, xs.back().z());
      }
    }
    if (!std::isfinite(z_min)) continue;
    m.cell = std::max(2.0, std::ceil(std::max(K.fx, K.fy) * kLinkResolution / z_min));
    m.cols = static_cast<int>(std::ceil(K.width / m.cell));
    m.rows = static_cast<int>(std::ceil(K.height / m.cell));
    std::vector<float> raw(static_cast<size_t>(m.cols) * static_cast<size_t>(m.rows), INFINITY);
    for (const Eigen::Vector3d& x : xs) {
      if (!(x.z() > 0)) continue;
      const double u = (m.fx * x.x() / x.z() + m.cx) / m.cell,
                   v = (m.fy * x.y() / x.z() + m.cy) / m.cell;
      if (!(u >= 0 && v >= 0 && u < m.cols && v < m.rows)) continue;
      float& d = raw[static_cast<size_t>(v) * static_cast<size_t>(m.cols) + static_cast<size_t>(u)];
      d = std::min(d, static_cast<float>(x.z()));
    }
    // Grown by one cell (the nearest depth of the 3 x 3 neighbourhood): no holes between samples.
    m.depth.assign(raw.size(), INFINITY);
    for (int v = 0; v < m.rows; ++v) {
      for (int u = 0; u < m.cols; ++u) {
        float d = INFINITY;
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu >= 0 && vv >= 0 && uu < m.cols && vv < m.rows)
              d = std::min(d, raw[static_cast<size_t>(vv) * m.cols + uu]);
          }
        }
        m.depth[static_cast<size_t>(v) * m.cols + u] = d;
      }
    }
  }
  return maps;
}

bool ObstacleDetector::SeenThrough(const tracker::FrameSet& frames, size_t from,
                                   const Eigen::Vector3d& p_base) const {
  // Space carving: another camera whose ray to p measures clearly past it (every valid pixel of
  // the 3 x 3 around p's projection farther than p by see_through_margin_m) looks through the
  // place where p would be, so nothing opaque is there: p is the first camera's artefact (a ToF
  // pixel mixing two depths, a flying pixel). A camera that sees something in front of p, or
  // nothing, cannot tell.
  for (size_t c = 0; c < frames.frames.size(); ++c) {
    if (c == from) continue;
    const tracker::DepthFrame& f = frames.frames[c];
    const CameraIntrinsics& K = f.intrinsics;
    if (K.width <= 0 || K.height <= 0 ||
        f.depth.size() != static_cast<size_t>(K.width) * static_cast<size_t>(K.height))
      continue;
    const Eigen::Vector3d x = f.T_world_camera.inverse(Eigen::Isometry) * p_base;
    if (!(x.z() > 0)) continue;
    const long u = std::lround(K.fx * x.x() / x.z() + K.cx),
               v = std::lround(K.fy * x.y() / x.z() + K.cy);
    if (u < 1 || v < 1 || u >= K.width - 1 || v >= K.height - 1) continue;
    bool past = true;
    int valid = 0;
    for (long dv = -1; dv <= 1 && past; ++dv) {
      for (long du = -1; du <= 1 && past; ++du) {
        const float d = f.depth[static_cast<size_t>(v + dv) * static_cast<size_t>(K.width) +
                                static_cast<size_t>(u + du)];
        if (!(d > 0) || !std::isfinite(d)) continue;
        ++valid;
        past = d > x.z() + config_.see_through_margin_m;
      }
    }
    if (past && valid > 0) return true;
  }
  return false;
}

// Long (over ~80 lines) on purpose: the detector's pipeline in order (points, explained by the
// robot, voxel clusters, rules), sharing one pass's buffers.
ObstacleCloud ObstacleDetector::Detect(const tracker::FrameSet& frames,
                                       const Eigen::VectorXd& q) const {
  const LinkPoses T_base_link = ForwardKinematics(model_, q);  // throws for a bad q
  tracker::BackProjectionConfig bp;
  bp.pixel_stride = config_.pixel_stride;
  bp.workspace = config_.workspace;
  bp.table_clearance_m = -1;  // the table is a known object, removed below with the others
  const tracker::WorldCloud cloud = tracker::BackProject(frames, bp);

  ObstacleCloud out;
  out.observed = static_cast<long>(cloud.size());

  // Each link's pose inverted once, and its bounding sphere in the base frame.
  struct Posed {
    const LinkIndex* index;
    Eigen::Isometry3d T_link_base;
    Eigen::Vector3d centre_base;
    double reach2;  // (radius + margin)^2: farther from the centre cannot be within the margin
  };
  const double margin = config_.robot_margin_m, margin2 = margin * margin;
  std::vector<Posed> links;
  for (const auto& li : link_index_) {
    const Eigen::Isometry3d& T = T_base_link[li->link];
    links.push_back(
        {li.get(), T.inverse(Eigen::Isometry), T * li->centre, std::pow(li->radius + margin, 2)});
  }

  // The robot's shadow in each camera: a coarse z-buffer of the posed model's surface samples
  // (cells of about the samples' spacing in pixels, grown by one cell). A point that a camera
  // sees at or behind the robot's surface in a cell the robot covers cannot be an object the
  // robot hides: it is the robot's own measurement pushed back (ToF multipath, flying pixels).
  const std::vector<ShadowMap> shadows = Shadows(frames, T_base_link);

  std::vector<Eigen::Vector3d> unexplained;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3d p = cloud.points[i].cast<double>();
    const size_t cam = static_cast<size_t>(cloud.camera[i]);
    bool explained =
        (cam < shadows.size() && shadows[cam].Shadowed(p, margin)) || SeenThrough(frames, cam, p);
    for (const KnownObject& o : known_) {
      if (o.SignedDistance(p) < config_.environment_margin_m) {
        explained = true;
        break;
      }
    }
    for (size_t k = 0; k < links.size() && !explained; ++k) {
      if ((p - links[k].centre_base).squaredNorm() > links[k].reach2) continue;
      explained = links[k].index->Nearest(links[k].T_link_base * p).second <= margin2;
    }
    if (!explained) unexplained.push_back(p);
  }
  out.unexplained = static_cast<long>(unexplained.size());
  if (unexplained.empty()) return out;

  // Voxels: the points sorted by voxel key (stable, so that each mean sums in point order).
  const double voxel = config_.voxel_m;
  std::vector<std::pair<VoxelKey, size_t>> keyed(unexplained.size());
  for (size_t i = 0; i < unexplained.size(); ++i) keyed[i] = {KeyOf(unexplained[i], voxel), i};
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<VoxelKey> keys;
  std::vector<Eigen::Vector3d> means;
  for (size_t i = 0; i < keyed.size();) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t j = i;
    for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j)
      sum += unexplained[keyed[j].second];
    keys.push_back(keyed[i].first);
    means.push_back(sum / static_cast<double>(j - i));
    i = j;
  }

  // Connected components over the 26-neighbourhood (keys sorted: neighbours by binary search),
  // labelled in key order.
  std::vector<int> label(keys.size(), -1);
  std::vector<int> component_size;
  std::vector<size_t> stack;
  for (size_t seed = 0; seed < keys.size(); ++seed) {
    if (label[seed] >= 0) continue;
    const int c = static_cast<int>(component_size.size());
    component_size.push_back(0);
    label[seed] = c;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const size_t v = stack.back();
      stack.pop_back();
      ++component_size[c];
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            if (dx == 0 && dy == 0 && dz == 0) continue;
            const VoxelKey n{keys[v][0] + dx, keys[v][1] + dy, keys[v][2] + dz};
            const auto it = std::lower_bound(keys.begin(), keys.end(), n);
            if (it == keys.end() || *it != n) continue;
            const size_t u = static_cast<size_t>(it - keys.begin());
            if (label[u] >= 0) continue;
            label[u] = c;
            stack.push_back(u);
          }
        }
      }
    }
  }
  for (int size : component_size) out.clusters += size >= config_.min_cluster_voxels ? 1 : 0;
  for (size_t v = 0; v < keys.size(); ++v) {
    if (component_size[label[v]] >= config_.min_cluster_voxels) out.points.push_back(means[v]);
  }
  return out;
}

Separation ObstacleDetector::Separate(const ObstacleCloud& obstacles, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd) const {
  const LinkPoses T_base_link = ForwardKinematics(model_, q);  // throws for a bad q
  if (qd.size() != model_.dof()) {
    throw std::invalid_argument("ObstacleDetector::Separate: expected " +
                                std::to_string(model_.dof()) + " joint velocities, got " +
                                std::to_string(qd.size()));
  }
  if (!qd.allFinite())
    throw std::invalid_argument("ObstacleDetector::Separate: expected finite joint velocities");
  for (size_t i = 0; i < obstacles.points.size(); ++i) {
    if (!obstacles.points[i].allFinite()) {
      throw std::invalid_argument("ObstacleDetector::Separate: obstacle point " +
                                  std::to_string(i) + " is not finite");
    }
  }

  Separation s;
  s.per_link_m.assign(model_.links.size(), kInf);
  if (obstacles.points.empty()) return s;
  for (const auto& li : link_index_) {
    const Eigen::Isometry3d& T = T_base_link[li->link];
    const Eigen::Isometry3d T_link_base = T.inverse(Eigen::Isometry);
    const Eigen::Vector3d centre_base = T * li->centre;
    double best = kInf;
    size_t best_obstacle = 0, best_sample = 0;
    for (size_t i = 0; i < obstacles.points.size(); ++i) {
      const Eigen::Vector3d& o = obstacles.points[i];
      // Every sample is at least |o - centre| - radius away (triangle inequality).
      if ((o - centre_base).norm() - li->radius >= best) continue;
      const auto [j, d2] = li->Nearest(T_link_base * o);
      if (std::sqrt(d2) < best) {
        best = std::sqrt(d2);
        best_obstacle = i;
        best_sample = j;
      }
    }
    s.per_link_m[li->link] = best;
    if (best < s.distance_m) {
      s.distance_m = best;
      s.link = li->link;
      s.robot_point = T * link_surfaces_[li->link].points[best_sample];
      s.obstacle_point = obstacles.points[best_obstacle];
    }
  }
  if (s.link < 0) return s;

  // The closest robot point's velocity J(q) qd, along the unit vector towards the obstacle.
  const Eigen::Vector3d v = PointJacobian(model_, T_base_link, s.link, s.robot_point) * qd;
  const Eigen::Vector3d towards = s.obstacle_point - s.robot_point;
  const double n = towards.norm();
  s.robot_speed_m_s =
      n > 1e-12 ? std::max(0.0, v.dot(towards / n)) : v.norm();  // touching: any motion closes
  return s;
}

}  // namespace armsight::control
