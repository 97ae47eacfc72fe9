#include "tracker/link_models.hpp"

#include "robots/link_cloud.hpp"

#include <nanoflann.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace armsight::tracker {

namespace {

struct PointsAdaptor {
  const std::vector<Eigen::Vector3f>* pts;
  size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(size_t i, size_t d) const { return (*pts)[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>,
                                                 PointsAdaptor, 3>;

bool IsMoving(const RobotModel& robot, int link) {
  for (int l = link; robot.links[l].parent_joint >= 0;) {
    const Joint& j = robot.joints[robot.links[l].parent_joint];
    if (j.type != JointType::kFixed && (j.q_index >= 0 || j.mimic_q_index >= 0)) return true;
    l = j.parent_link;
  }
  return false;
}

/// Voxel thinning: the first point of each voxel of size `spacing`, in point order.
std::vector<int> Thin(const std::vector<Eigen::Vector3f>& pts, double spacing) {
  std::unordered_map<std::int64_t, int> seen;
  std::vector<int> keep;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3i k = (pts[i].cast<double>() / spacing).array().floor().cast<int>();
    const std::int64_t key = (static_cast<std::int64_t>(k.x() + (1 << 20)) << 42) ^
                             (static_cast<std::int64_t>(k.y() + (1 << 20)) << 21) ^
                             (k.z() + (1 << 20));
    if (seen.emplace(key, static_cast<int>(i)).second) keep.push_back(static_cast<int>(i));
  }
  return keep;
}

}  // namespace

struct LinkModels::KdTree {
  PointsAdaptor adaptor;
  Tree tree;
  explicit KdTree(const std::vector<Eigen::Vector3f>& pts)
      : adaptor{&pts}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
  int Nearest(const Eigen::Vector3f& p) const {
    unsigned int idx = 0;
    float d2 = 0;
    return tree.knnSearch(p.data(), 1, &idx, &d2) == 1 ? static_cast<int>(idx) : -1;
  }
};

/// Nearest model point per voxel centre over the link's grown bounds (-1: none within reach).
/// Stored brick by brick (4x4x4 voxels, 128 bytes each at 16 bits): the lookups are the
/// association's cache misses, and consecutive observed points (neighbours in the image, so in
/// space) can share a brick where a plain z-y-x array puts voxels one step apart in z a plane apart
/// in memory. Measured: a few per cent of an update (docs/performance.md, "Where the fit stops").
struct LinkModels::Field {
  Eigen::Vector3f origin;  // corner of voxel (0,0,0)
  float inv_voxel = 1;
  Eigen::Vector3i dims;    // voxels
  Eigen::Vector3i bricks;  // dims / 4, rounded up
  // The nearest point's index per voxel: 16 bits where the link has fewer than 65535 points
  // (kNone16 for none), which halves the field and so its cache misses; else 32 bits (-1: none).
  static constexpr std::uint16_t kNone16 = 0xFFFF;
  bool narrow = false;
  std::vector<std::uint16_t> nearest16;
  std::vector<std::int32_t> nearest32;
  void Allocate(size_t voxels, size_t points) {
    narrow = points < kNone16;
    if (narrow)
      nearest16.assign(voxels, kNone16);
    else
      nearest32.assign(voxels, -1);
  }
  void Store(size_t index, int i) {
    if (narrow)
      nearest16[index] = static_cast<std::uint16_t>(i);
    else
      nearest32[index] = i;
  }
  size_t Index(int x, int y, int z) const {
    const size_t brick =
        (static_cast<size_t>(z >> 2) * bricks.y() + (y >> 2)) * bricks.x() + (x >> 2);
    return brick * 64 + static_cast<size_t>((z & 3) << 4 | (y & 3) << 2 | (x & 3));
  }
  int Lookup(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f g = (p - origin) * inv_voxel;
    const int x = static_cast<int>(g.x()), y = static_cast<int>(g.y()), z = static_cast<int>(g.z());
    if (g.x() < 0 || g.y() < 0 || g.z() < 0 || x >= dims.x() || y >= dims.y() || z >= dims.z())
      return -1;
    const size_t index = Index(x, y, z);
    if (!narrow) return nearest32[index];
    const std::uint16_t i = nearest16[index];
    return i == kNone16 ? -1 : i;
  }
};

LinkModels::LinkModels(const RobotModel& robot, const ArticulatedConfig& config, WorkerPool* pool)
    : search_(config.search), margin_(static_cast<float>(config.max_correspondence_m)),
      field_voxel_(static_cast<float>(config.field_voxel_m)),
      sparse_spacing_(config.model_to_observation_spacing_m) {
  LinkCloudOptions options;
  options.resolution = config.model_resolution_m;
  options.view_subdivisions = config.model_view_subdivisions;
  // Each link's surface sampled on its own (side by side on the pool's threads), kept in link
  // order.
  std::vector<SurfaceCloud> clouds(robot.links.size());
  ForChunks(pool, robot.links.size(), [&](size_t l0, size_t l1, int) {
    for (size_t l = l0; l < l1; ++l) {
      if (!robot.links[l].visual.empty())
        clouds[l] = SampleLinkCloud(robot.links[l].visual, options);
    }
  });
  for (size_t l = 0; l < robot.links.size(); ++l) {
    const SurfaceCloud& cloud = clouds[l];
    if (cloud.size() == 0) continue;
    LinkModel m;
    m.link = static_cast<int>(l);
    m.moving = IsMoving(robot, m.link);
    for (size_t i = 0; i < cloud.size(); ++i) {
      m.points.push_back(cloud.points[i].cast<float>());
      m.normals.push_back(cloud.normals[i].normalized().cast<float>());
      m.bounds.extend(m.points.back());
    }
    m.bounds.min().array() -= margin_;
    m.bounds.max().array() += margin_;
    m.sparse = Thin(m.points, config.model_to_observation_spacing_m);
    m.accuracy_m = config.model_accuracy_m;
    models_.push_back(std::move(m));
  }
  trees_.resize(models_.size());
  fields_.resize(models_.size());
  for (size_t m = 0; m < models_.size(); ++m) BuildSearch(m, pool);
}

void LinkModels::BuildSearch(size_t index, WorkerPool* pool) {
  const LinkModel& m = models_[index];
  trees_[index] = std::make_unique<KdTree>(m.points);
  fields_[index].reset();
  if (search_ != CorrespondenceSearch::kDistanceField) return;
  auto f = std::make_unique<Field>();
  const float voxel = field_voxel_;
  f->origin = m.bounds.min();
  f->inv_voxel = 1.0f / voxel;
  f->dims = (m.bounds.sizes() / voxel).array().ceil().cast<int>().max(1);
  f->bricks = (f->dims.array() + 3) / 4;
  f->Allocate(static_cast<size_t>(f->bricks.prod()) * 64, m.points.size());
  // Keep a voxel's answer when its nearest point may be within the margin of some query in it.
  const float reach = margin_ + 0.5f * std::sqrt(3.0f) * voxel;
  const KdTree& tree = *trees_[index];
  // Slabs of whole bricks (4 z-planes) side by side: each a contiguous part of the field.
  ForChunks(pool, static_cast<size_t>(f->bricks.z()), [&](size_t b0, size_t b1, int) {
    for (int z = static_cast<int>(4 * b0); z < std::min(f->dims.z(), static_cast<int>(4 * b1));
         ++z) {
      for (int y = 0; y < f->dims.y(); ++y) {
        for (int x = 0; x < f->dims.x(); ++x) {
          const Eigen::Vector3f c =
              f->origin + voxel * Eigen::Vector3f(x + 0.5f, y + 0.5f, z + 0.5f);
          const int i = tree.Nearest(c);
          if (i >= 0 && (m.points[i] - c).norm() <= reach) { f->Store(f->Index(x, y, z), i); }
        }
      }
    }
  });
  fields_[index] = std::move(f);
}

void LinkModels::SetSurface(size_t index, std::vector<Eigen::Vector3f> points,
                            std::vector<Eigen::Vector3f> normals, std::vector<float> accuracy,
                            WorkerPool* pool) {
  if (index >= models_.size() || points.size() != normals.size() || points.empty() ||
      accuracy.size() != points.size())
    throw std::invalid_argument("LinkModels::SetSurface: bad model index or point set");
  LinkModel& m = models_[index];
  m.points = std::move(points);
  m.normals = std::move(normals);
  m.bounds.setEmpty();
  for (const Eigen::Vector3f& p : m.points) m.bounds.extend(p);
  m.bounds.min().array() -= margin_;
  m.bounds.max().array() += margin_;
  m.sparse = Thin(m.points, sparse_spacing_);
  m.accuracy = std::move(accuracy);
  BuildSearch(index, pool);
}

LinkModels::~LinkModels() = default;

int LinkModels::Nearest(int m, const Eigen::Vector3f& p_link) const {
  if (!models_[m].bounds.contains(p_link)) return -1;
  if (search_ == CorrespondenceSearch::kDistanceField) return fields_[m]->Lookup(p_link);
  const int i = trees_[m]->Nearest(p_link);
  return i >= 0 && (models_[m].points[i] - p_link).squaredNorm() <= margin_ * margin_ ? i : -1;
}

bool LinkModels::inaccurate() const {
  for (const LinkModel& m : models_) {
    if (m.accuracy_m > 0) return true;
    for (float a : m.accuracy) {
      if (a > 0) return true;
    }
  }
  return false;
}

size_t LinkModels::total_points() const {
  size_t n = 0;
  for (const LinkModel& m : models_) n += m.points.size();
  return n;
}

}  // namespace armsight::tracker
