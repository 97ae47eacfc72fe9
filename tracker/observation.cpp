#include "tracker/observation.hpp"

#include "tracker/back_projection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armsight::tracker {

Observation::Observation(const FrameSet& frames, const ArticulatedConfig& config, WorkerPool* pool)
    : smooth_depth_(config.back_projection.smooth_depth),
      smooth_band_(static_cast<float>(config.back_projection.smooth_depth_band_m)) {
  // Back-projected unsmoothed: the thinning below picks points by their index alone, so only the
  // points it keeps are smoothed (SmoothedPoint: the same numbers as BackProject's smoothing).
  BackProjectionConfig unsmoothed = config.back_projection;
  unsmoothed.smooth_depth = false;
  WorldCloud cloud = BackProject(frames, unsmoothed, pool);
  std::vector<Eigen::Matrix3f>
      R_world_camera;  // per frame (cloud.camera's index), for the smoothing
  std::vector<Eigen::Vector3f> t_world_camera;
  if (smooth_depth_) {
    for (const DepthFrame& f : frames.frames) {
      R_world_camera.push_back(f.T_world_camera.linear().cast<float>());
      t_world_camera.push_back(f.T_world_camera.translation().cast<float>());
    }
  }
  // Uniform thinning to the point budget (keeps the pixel pattern's coverage of every camera).
  const size_t n = cloud.points.size();
  const size_t max_points = static_cast<size_t>(config.max_observed_points) *
                            (config.link_balanced_thinning ? kCandidateFactor : 1);
  const size_t keep = std::min(n, max_points);
  points_.reserve(keep);
  viewpoints_.reserve(keep);
  rays_.reserve(keep);
  for (size_t k = 0; k < keep; ++k) {
    const size_t i = k * n / keep;
    const size_t ci = static_cast<size_t>(cloud.camera[i]);
    points_.push_back(smooth_depth_
                          ? SmoothedPoint(frames.frames[ci], R_world_camera[ci], t_world_camera[ci],
                                          cloud.pixel[i], smooth_band_)
                          : cloud.points[i]);
    viewpoints_.push_back(cloud.camera_centres[cloud.camera[i]]);
    rays_.push_back((points_.back() - viewpoints_.back()).normalized());
  }
  for (const DepthFrame& f : frames.frames) {
    const CameraIntrinsics& K = f.intrinsics;
    if (K.width <= 0 || K.height <= 0 || f.depth.size() != static_cast<size_t>(K.width) * K.height)
      continue;
    const Eigen::Isometry3d T_camera_world = f.T_world_camera.inverse();
    cameras_.push_back({&f, T_camera_world.linear().cast<float>(),
                        T_camera_world.translation().cast<float>(),
                        f.T_world_camera.linear().cast<float>(),
                        f.T_world_camera.translation().cast<float>(), !K.distortion.IsZero()});
  }
}

void Observation::ThinBalanced(size_t budget, const std::vector<int>& group, int proportional) {
  if (group.size() != points_.size()) {
    throw std::invalid_argument("Observation::ThinBalanced: " + std::to_string(group.size()) +
                                " groups for " + std::to_string(points_.size()) + " points");
  }
  if (points_.size() <= budget) return;
  const int ng = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
  std::vector<std::vector<size_t>> members(static_cast<size_t>(std::max(ng, 0)));
  for (size_t k = 0; k < group.size(); ++k) {
    if (group[k] < 0) throw std::invalid_argument("Observation::ThinBalanced: negative group");
    members[static_cast<size_t>(group[k])].push_back(k);
  }
  // Water-filling: the smallest strata first, each taking min(size, what is left / strata left).
  std::vector<size_t> order(members.size());
  for (size_t g = 0; g < order.size(); ++g) order[g] = g;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return members[a].size() < members[b].size(); });
  std::vector<size_t> quota(members.size(), 0);
  size_t left = budget, strata = 0;
  for (const auto& m : members) strata += !m.empty();
  if (proportional >= 0 && static_cast<size_t>(proportional) < members.size() &&
      !members[proportional].empty()) {
    quota[proportional] = members[proportional].size() * budget / points_.size();
    left -= quota[proportional];
    --strata;
  }
  for (size_t g : order) {
    if (members[g].empty() || static_cast<int>(g) == proportional) continue;
    quota[g] = std::min(members[g].size(), left / strata);
    left -= quota[g];
    --strata;
  }
  std::vector<char> keep(points_.size(), 0);
  for (size_t g = 0; g < members.size(); ++g) {
    const size_t n = members[g].size();
    for (size_t k = 0; k < quota[g]; ++k) keep[members[g][k * n / quota[g]]] = 1;  // quota <= n
  }
  size_t out = 0;
  for (size_t k = 0; k < points_.size(); ++k) {
    if (!keep[k]) continue;
    points_[out] = points_[k];
    viewpoints_[out] = viewpoints_[k];
    rays_[out] = rays_[k];
    ++out;
  }
  points_.resize(out);
  viewpoints_.resize(out);
  rays_.resize(out);
}

Observation::Match Observation::ProjectiveMatch(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                                                float occlusion_margin, float max_distance,
                                                Eigen::Vector3f& partner) const {
  Match result = Match::kUnknown;
  for (const Camera& c : cameras_) {
    if (n.dot(c.centre_world - p) <= 0) continue;  // back-facing
    const Eigen::Vector3f pc = c.R_camera_world * p + c.t_camera_world;
    if (pc.z() <= 0) continue;
    const CameraIntrinsics& K = c.frame->intrinsics;
    double u, v;
    if (c.distorted) {
      const Eigen::Vector2d uv = Project(K, pc.cast<double>());
      u = uv.x();
      v = uv.y();
    } else {
      u = K.fx * pc.x() / pc.z() + K.cx;
      v = K.fy * pc.y() / pc.z() + K.cy;
    }
    const int iu = static_cast<int>(std::lround(u)), iv = static_cast<int>(std::lround(v));
    if (iu < 0 || iv < 0 || iu >= K.width || iv >= K.height) continue;
    const float d = smooth_depth_
                        ? SmoothedDepth(c.frame->depth, K.width, K.height, iu, iv, smooth_band_)
                        : c.frame->depth[static_cast<size_t>(iv) * K.width + iu];
    if (!(d > 0) || !std::isfinite(d)) continue;  // no depth: cannot tell
    if (d < pc.z() - occlusion_margin) continue;  // something nearer hides it
    const Eigen::Vector3f q_cam =
        c.distorted ? Unproject(K, iu, iv, d).cast<float>()
                    : Eigen::Vector3f(static_cast<float>((iu - K.cx) / K.fx) * d,
                                      static_cast<float>((iv - K.cy) / K.fy) * d, d);
    const Eigen::Vector3f q = c.R_world_camera * q_cam + c.centre_world;
    if ((q - p).squaredNorm() > max_distance * max_distance) {
      result = Match::kMissed;
      continue;
    }
    partner = q;
    return Match::kMatched;
  }
  return result;
}

}  // namespace armsight::tracker
