#include "harness/pipeline/scoring.hpp"

#include "robots/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace armsight::harness {

double Percentile(std::vector<double> v, double p) {
  if (!(p >= 0 && p <= 1))
    throw std::invalid_argument("Percentile: expected p in [0, 1], got " + std::to_string(p));
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double x = p * (v.size() - 1);
  const size_t i = static_cast<size_t>(x);
  return i + 1 < v.size() ? v[i] + (x - i) * (v[i + 1] - v[i]) : v[i];
}

double JointError(const RobotModel& robot, int j, double q_est, double q_true) {
  // A turn of 360 deg is the same pose: the error is the shorter way round (359 vs 1: -2).
  const double d = q_est - q_true;
  return robot.joints[robot.q_joints[j]].type == JointType::kPrismatic
             ? d
             : std::remainder(d, 2 * M_PI);
}

RunSummary ScoreRecords(const std::vector<FrameRecord>& records, const RobotModel& robot,
                        const RobotModel& believed, const std::vector<int>& scored) {
  constexpr double kDeg = 180.0 / M_PI;
  const int dof = robot.dof();
  const int tcp = TcpLink(robot);
  const int tcp_believed = believed.LinkIndex(robot.links[tcp].name);
  RunSummary s;
  s.frames = static_cast<int>(records.size());
  s.joint_rms_deg.assign(dof, 0);
  s.joint_max_deg.assign(dof, 0);
  std::vector<double> times_ms;
  std::vector<double> z2(dof, 0.0);
  std::vector<int> z_n(dof, 0);
  double tcp_se = 0;
  bool was_lost = false;
  for (const FrameRecord& r : records) {
    if (!r.dropped) {
      ++s.frames_tracked;
      s.frames_no_observation += r.no_observation;
      if (r.tracker_ms) times_ms.push_back(*r.tracker_ms);
      if (r.update_lost && !was_lost) ++s.lost_events;
      was_lost = r.update_lost;
    }
    s.frames_lost += r.lost;
    s.frames_unconfirmed += r.unconfirmed;
    if (!r.q_true) {
      s.tcp_err_mm.push_back(std::numeric_limits<double>::quiet_NaN());
      s.joint_err.emplace_back();
      continue;
    }
    ++s.frames_scored;
    Eigen::VectorXd err(dof);
    for (int j = 0; j < dof; ++j) err[j] = JointError(robot, j, r.q_est[j], (*r.q_true)[j]);
    s.joint_err.push_back(err);
    for (int j = 0; j < dof; ++j) {
      const double e = std::abs(err[j]) * kDeg;
      s.joint_rms_deg[j] += e * e;
      s.joint_max_deg[j] = std::max(s.joint_max_deg[j], e);
    }
    const bool flagged = r.lost || r.unconfirmed || r.no_observation;
    bool wrong = false;
    for (int j : scored) {
      // A joint whose own std admits the error (kWrongDeg within 2σ) is not confidently wrong.
      const bool admits = r.q_std.size() > j && !(r.q_std[j] * kDeg < kWrongDeg / 2);
      wrong =
          wrong || (std::abs(JointError(robot, j, r.q_est[j], (*r.q_true)[j])) * kDeg > kWrongDeg &&
                    !admits);
    }
    for (int j = 0; j < dof && !flagged && !r.dropped && r.q_std.size() == dof; ++j) {
      if (!(r.q_std[j] > 0) || !std::isfinite(r.q_std[j])) continue;
      const double z = JointError(robot, j, r.q_est[j], (*r.q_true)[j]) / r.q_std[j];
      z2[j] += z * z;
      ++z_n[j];
    }
    s.frames_wrong_unflagged += wrong && !flagged;
    const LinkPoses Tt = ForwardKinematics(robot, *r.q_true),
                    Te = ForwardKinematics(believed, r.q_est);
    const double e = (Tt[tcp].translation() - Te[tcp_believed].translation()).norm() * 1e3;
    s.tcp_err_mm.push_back(e);
    tcp_se += e * e;
    s.tcp_max_mm = std::max(s.tcp_max_mm, e);
  }
  s.frames_dropped = s.frames - s.frames_tracked;
  s.joint_std_z_rms.assign(dof, std::numeric_limits<double>::quiet_NaN());
  for (int j = 0; j < dof; ++j) {
    if (z_n[j] > 0) s.joint_std_z_rms[j] = std::sqrt(z2[j] / z_n[j]);
  }
  if (s.frames_scored > 0) {
    for (double& v : s.joint_rms_deg) v = std::sqrt(v / s.frames_scored);
    for (int j : scored) s.joint_rms_deg_mean += s.joint_rms_deg[j] / scored.size();
    s.tcp_rms_mm = std::sqrt(tcp_se / s.frames_scored);
  }
  s.tracker_ms_median = Percentile(times_ms, 0.5);
  s.tracker_ms_p95 = Percentile(times_ms, 0.95);
  return s;
}

}  // namespace armsight::harness
