#include "tracker/model_refinement.hpp"

#include "robots/kinematics.hpp"
#include "tracker/articulated_terms.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace armsight::tracker {

namespace {

constexpr std::int64_t kBias = 1 << 20;  // cell coordinates are offset to stay positive
constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;

std::int64_t Pack(const Eigen::Vector3i& k) {
  return ((k.x() + kBias) << 42) | ((k.y() + kBias) << 21) | (k.z() + kBias);
}

Eigen::Vector3i Unpack(std::int64_t key) {
  return {static_cast<int>(((key >> 42) & kMask) - kBias),
          static_cast<int>(((key >> 21) & kMask) - kBias), static_cast<int>((key & kMask) - kBias)};
}

}  // namespace

ModelRefiner::ModelRefiner(const RobotModel& robot, LinkModels& models,
                           const ArticulatedConfig& config)
    : robot_(robot), models_(models), config_(config) {
  const auto& lm = models_.models();
  links_.resize(lm.size());
  for (size_t m = 0; m < lm.size(); ++m) {
    Link& L = links_[m];
    L.points = lm[m].points;
    L.normals = lm[m].normals;
    for (const Eigen::Vector3f& p : L.points) {
      const std::int64_t key = Key(p);
      L.point_cell.push_back(key);
      L.cells.try_emplace(key);
    }
    const int link = lm[m].link;
    for (const Joint& j : robot_.joints) {
      if (j.type == JointType::kFixed || j.q_index < 0) continue;
      if (j.child_link == link) {  // its own joint: the axis through the link origin
        L.neighbours.push_back(j.q_index);
        L.axis_point.push_back(Eigen::Vector3d::Zero());
        L.axis_dir.push_back(j.axis);
      } else if (j.parent_link == link) {
        L.neighbours.push_back(j.q_index);
        L.axis_point.push_back(j.T_parent_joint.translation());
        L.axis_dir.push_back(j.T_parent_joint.linear() * j.axis);
      }
    }
    L.range_lo.assign(L.neighbours.size(), std::numeric_limits<double>::infinity());
    L.range_hi.assign(L.neighbours.size(), -std::numeric_limits<double>::infinity());
    for (int l = lm[m].link; robot_.links[l].parent_joint >= 0;) {
      const Joint& j = robot_.joints[robot_.links[l].parent_joint];
      if (j.type != JointType::kFixed && j.q_index >= 0) L.joints.push_back(j.q_index);
      if (j.type != JointType::kFixed && j.mimic_q_index >= 0) L.joints.push_back(j.mimic_q_index);
      l = j.parent_link;
    }
  }
}

std::int64_t ModelRefiner::Key(const Eigen::Vector3f& p) const {
  return Pack((p.cast<double>() / config_.refine.voxel_m).array().floor().cast<int>());
}

bool ModelRefiner::Promotable(const Link& L, std::int64_t key, const Cell& c) const {
  if (c.promoted) return true;
  if (c.frames < config_.refine.min_frames || c.points == 0) return false;
  if (c.from_reset) return true;
  const double tell = 2 * config_.refine.voxel_m;
  const Eigen::Vector3d p = (Unpack(key).cast<double>().array() + 0.5) * config_.refine.voxel_m;
  for (size_t k = 0; k < L.neighbours.size(); ++k) {
    const double lever = L.axis_dir[k].cross(p - L.axis_point[k]).norm();
    if (!(lever * (L.range_hi[k] - L.range_lo[k]) >= tell)) continue;  // not moved enough yet
    if (c.q_lo.size() != L.neighbours.size() || lever * (c.q_hi[k] - c.q_lo[k]) < tell)
      return false;
  }
  return true;
}

bool ModelRefiner::Contradicted(const Cell& c) const {
  if (c.judged < config_.refine.min_frames) return false;
  return c.miss > 0.5 || (c.matched > 0 && std::abs(c.offset) > config_.refine.max_offset_m);
}

double ModelRefiner::LearnedAccuracy(const Cell& c) const {
  // Where the cell's points were put: the pose's std at them, and the floor (the cell size,
  // what a centroid of few noisy points leaves).
  const double pose_var = c.points > 0 ? c.sum_pose_var / c.points : 0;
  return std::sqrt(pose_var + config_.refine.accuracy_m * config_.refine.accuracy_m);
}

// Long (over ~80 lines) on purpose: the judgement of the model and the collection of the
// points share the posed links.
bool ModelRefiner::Learn(const Observation& obs, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& q_std, int frames, bool rebuild, WorkerPool* pool) {
  ++frame_;
  const auto& lm = models_.models();
  const size_t nm = lm.size();
  detail::PosedLinks posed;
  const LinkPoses poses = ForwardKinematics(robot_, q);
  posed.Set(lm, poses);
  // The pose's variance at a point p (world) of link model m: Σ_j std_j² |∂p/∂q_j|² over the
  // joints that move it (each link frame's Jacobian), m²; 0 on a link no joint moves.
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> J(nm);
  for (size_t m = 0; m < nm; ++m) {
    if (lm[m].moving) J[m] = FrameJacobian(robot_, poses, lm[m].link);
  }
  const Eigen::VectorXd var_q = q_std.cwiseAbs2();
  auto pose_var = [&](size_t m, const Eigen::Vector3f& p) {
    if (J[m].cols() != q.size()) return 0.0;
    const Eigen::Vector3d r = (p - posed.T[m].t).cast<double>();
    double v = 0;
    for (int j : links_[m].joints) {
      const Eigen::Vector3d dp =
          J[m].col(j).head<3>() + Eigen::Vector3d(J[m].col(j).tail<3>()).cross(r);
      v += var_q[j] * dp.squaredNorm();
    }
    return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
  };
  // A point is learned where the pose puts it to max_point_std_m; a cell is judged where to
  // half max_offset_m (a drop is cheaper than a wrong cell: the surface is learned again).
  const double learn_var = config_.refine.max_point_std_m * config_.refine.max_point_std_m;
  const double judge_var = 0.25 * config_.refine.max_offset_m * config_.refine.max_offset_m;
  const float margin = static_cast<float>(config_.occlusion_margin_m);
  const float reach = static_cast<float>(config_.refine.match_distance_m);
  const double alpha = 1.0 / config_.refine.min_frames;
  // The model as it stands, judged where the cameras see it: one judgement per cell and frame.
  Eigen::Vector3f partner;
  for (size_t m = 0; m < nm; ++m) {
    Link& L = links_[m];
    const detail::PoseF& T = posed.T[m];
    for (size_t i = 0; i < lm[m].points.size(); ++i) {
      auto it = L.cells.find(Key(lm[m].points[i]));
      if (it == L.cells.end() || it->second.last_judged == frame_) continue;
      const Eigen::Vector3f p = T.R * lm[m].points[i] + T.t;
      if (!(pose_var(m, p) <= judge_var)) continue;
      const Eigen::Vector3f n = T.R * lm[m].normals[i];
      const Observation::Match match = obs.ProjectiveMatch(p, n, margin, reach, partner);
      if (match == Observation::Match::kUnknown) continue;
      Cell& c = it->second;
      c.last_judged = frame_;
      // Exponential averages over about min_frames judgements (a frame of weight f counts f
      // times), so that a surface whose data moved away (a point learned on the wrong link, a
      // hand that left) is dropped within a few frames, whatever it matched before.
      const double keep = c.judged == 0 ? 0 : std::pow(1 - alpha, frames);
      c.judged += frames;
      const bool missed = match == Observation::Match::kMissed;
      c.miss = keep * c.miss + (1 - keep) * (missed ? 1.0 : 0.0);
      if (!missed) {
        const double o = n.dot(partner - p);
        c.offset = c.matched == 0 ? o : keep * c.offset + (1 - keep) * o;
        ++c.matched;
      }
    }
  }
  // The observed points, each to the link whose posed model is nearest (within the search
  // margin): a point nearest a link whose pose is not known well enough there teaches no other
  // link.
  for (size_t k = 0; k < obs.size(); ++k) {
    const Eigen::Vector3f& p = obs.points()[k];
    float best = std::numeric_limits<float>::infinity();
    int bm = -1;
    for (size_t m = 0; m < nm; ++m) {
      float d2 = 0;
      if (detail::NearestOn(models_, posed, m, p, d2) >= 0 && d2 < best) {
        best = d2;
        bm = static_cast<int>(m);
      }
    }
    if (bm < 0) continue;
    const double var = pose_var(static_cast<size_t>(bm), p);
    if (!(var <= learn_var)) continue;
    const detail::PoseF& T = posed.T[static_cast<size_t>(bm)];
    const Eigen::Vector3f pl = T.R.transpose() * (p - T.t);
    const Eigen::Vector3f view = T.R.transpose() * (obs.viewpoints()[k] - p).normalized();
    Link& L = links_[static_cast<size_t>(bm)];
    Cell& c = L.cells[Key(pl)];
    // A learned cell stays where it was learned (at the start pose, or where first seen): were
    // it averaged on, each fit's small error would move it, and the next fit would follow.
    if (c.promoted) continue;
    if (frames > 1) c.from_reset = true;
    if (c.q_lo.size() != L.neighbours.size()) {
      c.q_lo.assign(L.neighbours.size(), std::numeric_limits<float>::infinity());
      c.q_hi.assign(L.neighbours.size(), -std::numeric_limits<float>::infinity());
    }
    for (size_t n = 0; n < L.neighbours.size(); ++n) {
      c.q_lo[n] = std::min(c.q_lo[n], static_cast<float>(q[L.neighbours[n]]));
      c.q_hi[n] = std::max(c.q_hi[n], static_cast<float>(q[L.neighbours[n]]));
    }
    c.sum_p += pl.cast<double>();
    c.sum_view += view.cast<double>();
    ++c.points;
    c.sum_pose_var += var;
    if (c.last_frame != frame_) {
      c.last_frame = frame_;
      c.frames += frames;
    }
    L.changed = true;
  }
  for (Link& L : links_) {
    for (size_t n = 0; n < L.neighbours.size(); ++n) {
      L.range_lo[n] = std::min(L.range_lo[n], q[L.neighbours[n]]);
      L.range_hi[n] = std::max(L.range_hi[n], q[L.neighbours[n]]);
    }
  }
  ++calls_;
  if (!rebuild && calls_ % config_.refine.every != 0) return false;
  bool rebuilt = false;
  for (size_t m = 0; m < nm; ++m) {
    if (!links_[m].changed) continue;
    Rebuild(m, pool);
    rebuilt = true;
  }
  return rebuilt;
}

void ModelRefiner::Rebuild(size_t m, WorkerPool* pool) {
  Link& L = links_[m];
  L.changed = false;
  // Judged wrong: the model's own points leave for good; a learned surface starts over.
  for (auto& [key, c] : L.cells) {
    if (!Contradicted(c)) continue;
    if (!c.original_dropped) {
      c.original_dropped = true;
    } else {
      c.sum_p.setZero();
      c.sum_view.setZero();
      c.frames = c.points = 0;
      c.sum_pose_var = 0;
      c.promoted = c.from_reset = false;
      c.q_lo.clear();
      c.q_hi.clear();
    }
    c.judged = c.matched = 0;
    c.miss = c.offset = 0;
  }
  // The surface: the model's own points where not judged wrong, then the learned cells where
  // the model has none of its own (any longer).
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<const Cell*> cell_of;  // each point's cell
  std::vector<bool> learned_point;
  std::map<std::int64_t, bool> own;  // cells that keep the model's own points
  for (size_t i = 0; i < L.points.size(); ++i) {
    const Cell& c = L.cells.at(L.point_cell[i]);
    if (c.original_dropped) continue;
    own[L.point_cell[i]] = true;
    points.push_back(L.points[i]);
    normals.push_back(L.normals[i]);
    cell_of.push_back(&c);
    learned_point.push_back(false);
  }
  // A learned cell: the centroid of its points, with the normal of the plane through the
  // neighbouring cells' centroids (5x5x5 cells), turned to the cameras that saw it (their mean
  // direction where too few).
  for (auto& [key, c] : L.cells) c.promoted = Promotable(L, key, c);
  auto learned = [&](const Cell& c) { return c.promoted; };
  auto centroid = [](const Cell& c) { return Eigen::Vector3d(c.sum_p / c.points); };
  for (const auto& [key, c] : L.cells) {
    if (!learned(c) || own.count(key)) continue;
    const Eigen::Vector3i k = Unpack(key);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> nb;
    for (int dz = -2; dz <= 2; ++dz) {
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          auto it = L.cells.find(Pack(k + Eigen::Vector3i(dx, dy, dz)));
          if (it == L.cells.end() || !learned(it->second)) continue;
          nb.push_back(centroid(it->second));
          mean += nb.back();
        }
      }
    }
    Eigen::Vector3d n = c.sum_view.normalized();
    if (nb.size() >= 6) {
      mean /= static_cast<double>(nb.size());
      Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
      for (const auto& x : nb) scatter += (x - mean) * (x - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
      const Eigen::Vector3d e = eig.eigenvectors().col(0);  // the smallest spread: the normal
      n = e.dot(c.sum_view) >= 0 ? e : -e;
    }
    points.push_back(centroid(c).cast<float>());
    normals.push_back(n.cast<float>());
    cell_of.push_back(&c);
    learned_point.push_back(true);
  }
  // Each point's accuracy, for the fit's model term, per patch of model_error_length_m: the RMS
  // over the patch's judged cells of their (averaged) offsets from the data (a surface tilted or
  // bent within the patch counts, not only its mean offset; the noise of the averages makes it
  // conservative), with, for a learned cell, the pose's std where it was learned and the floor
  // refine.accuracy_m. The model's own surface stays as good as the model is said to be
  // (model_accuracy_m) even where the data agrees with it, worse where it does not: the fit put
  // it where it agrees, so its agreement says little of how well it sits (with a wrist whose
  // few patches set the pose, taken as its accuracy it let joint 4 run 6-10 deg off with a
  // std of 1.7 deg: docs/journal/robot_model.md, session 4).
  auto patch_of = [&](const Eigen::Vector3f& p) {
    return Pack((p.cast<double>() / config_.model_error_length_m).array().floor().cast<int>());
  };
  std::map<std::int64_t, std::pair<double, int>> patch;  // Σ offset², judged cells
  for (size_t i = 0; i < points.size(); ++i) {
    auto& [sum, n] = patch[patch_of(points[i])];
    if (cell_of[i]->matched == 0) continue;
    sum += cell_of[i]->offset * cell_of[i]->offset;
    ++n;
  }
  std::vector<float> accuracy(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& [sum, n] = patch.at(patch_of(points[i]));
    const double bias2 = n > 0 ? sum / n : 0;
    const double own_a = config_.model_accuracy_m;
    const double a2 = learned_point[i]
                          ? bias2 + LearnedAccuracy(*cell_of[i]) * LearnedAccuracy(*cell_of[i])
                          : std::max(bias2, own_a * own_a);
    accuracy[i] = static_cast<float>(std::sqrt(a2));
  }
  if (!points.empty())
    models_.SetSurface(m, std::move(points), std::move(normals), std::move(accuracy), pool);
}

}  // namespace armsight::tracker
