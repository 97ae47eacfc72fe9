#include "harness/pipeline/closed_loop.hpp"

#include "harness/pipeline/scoring.hpp"
#include "harness/pipeline/sim_frames.hpp"
#include "robots/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::harness {

namespace {

control::KnownObject ToKnown(const std::string& name, const sim::Shape& shape,
                             const Eigen::Isometry3d& T_base_object) {
  control::KnownObject k;
  k.name = name;
  k.T_base_object = T_base_object;
  k.radius = shape.radius;
  k.length = shape.length;
  switch (shape.type) {
    case sim::ShapeType::kBox:
      k.shape = control::KnownObject::Shape::kBox;
      k.size = shape.box_size;
      break;
    case sim::ShapeType::kCylinder:
      k.shape = control::KnownObject::Shape::kCylinder;
      break;
    case sim::ShapeType::kCapsule:
      k.shape = control::KnownObject::Shape::kCapsule;
      break;
    case sim::ShapeType::kSphere:
      k.shape = control::KnownObject::Shape::kSphere;
      break;
  }
  return k;
}

Eigen::VectorXd Offset(const Scenario& s) {
  return s.belief.robot.HasEncoderOffset() ? s.belief.robot.encoder_offset
                                           : Eigen::VectorXd::Zero(s.robot.dof());
}

Eigen::Vector3d TcpTarget(const Scenario& s, const control::ServoController& c, int tcp_link) {
  if (s.servo->target_kind == control::ServoConfig::TargetKind::kTcp)
    return s.servo->T_base_tcp_target.translation();
  return ForwardKinematics(s.robot, c.target())[tcp_link]
      .translation();  // where the true tool is at the target
}

// m: one standard deviation of the robot point's position from the joints' stds (rad), each
// joint's std clamped to 5 deg (an unobservable joint that barely moves the point must not make
// the distance unknowable): sqrt(sum_j |J_j|^2 std_j^2).
double PointUncertainty(const RobotModel& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& std, int link, const Eigen::Vector3d& p_base) {
  if (link < 0 || std.size() != q.size()) return 0;
  const LinkPoses poses = ForwardKinematics(model, q);
  const Eigen::Matrix3Xd J = PointJacobian(model, poses, link, p_base);
  double var = 0;
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    const double sj = std::isfinite(std[j]) ? std::min(std[j], 5 * M_PI / 180) : 5 * M_PI / 180;
    var += J.col(j).squaredNorm() * sj * sj;
  }
  return std::sqrt(var);
}

}  // namespace

control::KnownObject KnownObjectOf(const sim::PlacedObject& o) {
  return ToKnown(o.name, o.shape, o.T_world_object);
}

std::vector<control::KnownObject> KnownEnvironment(const sim::Environment& env) {
  std::vector<control::KnownObject> known;
  if (env.table.enabled)
    known.push_back(
        ToKnown(sim::Environment::kTableName, env.table.shape(), env.table.T_world_table()));
  for (const sim::Obstacle& o : env.obstacles)
    known.push_back(ToKnown(o.name, o.shape, o.T_world_object));
  return known;
}

ClosedLoop::ClosedLoop(const Scenario& s)
    : s_(s), robot_(s.robot, Offset(s), s.trajectory->Position(0)), tcp_link_(TcpLink(s.robot)) {
  if (s.servo) {
    controller_ = std::make_unique<control::ServoController>(s.tracker_robot, *s.servo);
    controller_->Reset({0.0, StartEncoders(), Eigen::VectorXd::Zero(s.robot.dof())});
    tcp_target_ = TcpTarget(s, *controller_, tcp_link_);
  }
  if (s.safety_monitored) {
    detector_ = std::make_unique<control::ObstacleDetector>(
        s.tracker_robot, KnownEnvironment(s.environment), s.safety.obstacles);
    truth_surface_ = std::make_unique<control::ObstacleDetector>(
        s.robot, std::vector<control::KnownObject>{}, s.safety.obstacles);
    control::SeparationConfig sep = s.safety.separation;
    sep.reaction_time_s +=
        1.0 / s.cameras.front().rate_hz;  // an obstacle is seen at the next frame at the latest
    monitor_ = std::make_unique<control::SeparationMonitor>(sep);
  }
}

ClosedLoop::~ClosedLoop() = default;

const Eigen::VectorXd& ClosedLoop::target() const {
  static const Eigen::VectorXd none;
  return controller_ ? controller_->target() : none;
}

Eigen::VectorXd ClosedLoop::StartEncoders() const { return s_.trajectory->Position(0); }

sim::JointTarget ClosedLoop::PlaybackReference(double t) const {
  const double tau = tau_ + scale_ * std::max(0.0, t - t_);
  const Eigen::VectorXd q = s_.trajectory->Position(tau) - robot_.encoder_offset();
  return {q.cwiseMax(s_.robot.LowerLimits()).cwiseMin(s_.robot.UpperLimits()),
          s_.trajectory->Velocity(tau) * scale_};
}

sim::ReferenceFn ClosedLoop::Reference() {
  if (controller_) return robot_.Reference();
  return [this](double t) { return PlaybackReference(t); };
}

void ClosedLoop::Cycle(const FrameRecord& r, const tracker::FrameSet* set,
                       const tracker::TrackResult* result) {
  const control::JointFeedback fb = robot_.Read();
  ClosedLoopRow row;
  row.t = r.t;
  row.q_true = WithSag(s_, fb.q - robot_.encoder_offset());
  row.max_joint_speed = fb.qd.cwiseAbs().maxCoeff();

  control::SafetyDecision decision;
  if (monitor_) {
    if (set && result) {
      const control::ObstacleCloud obstacles = detector_->Detect(*set, result->q);
      last_separation_ = detector_->Separate(obstacles, result->q, fb.qd);
      row.obstacle_points = static_cast<int>(obstacles.points.size());
    }
    const control::Separation& sep = last_separation_;
    control::SafetyInput in;
    in.time = r.t;
    in.distance_m = sep.distance_m;
    in.robot_speed_m_s = sep.robot_speed_m_s;
    in.tracking_uncertainty_m =
        3 * PointUncertainty(s_.tracker_robot, r.q_est, r.q_std, sep.link, sep.robot_point);
    in.extra_reaction_time_s = r.age_s;
    decision = monitor_->Update(in);
    row.safety_state = control::SafetyStateName(decision.state);
    row.distance_m = decision.distance_m;
    row.raw_distance_m = sep.distance_m;
    row.protective_distance_m = decision.protective_distance_m;
    row.time_to_contact_s = decision.time_to_contact_s;
    row.robot_speed_m_s = sep.robot_speed_m_s;
    if (sep.link >= 0)
      row.closest_link = s_.tracker_robot.links[static_cast<size_t>(sep.link)].name;
    // The truth: the true robot's surface to every moving occluder (a person), at t.
    const LinkPoses poses = ForwardKinematics(s_.robot, row.q_true);
    const int first_occluder = static_cast<int>(s_.environment.obstacles.size());
    for (int k = first_occluder; k < s_.environment.ObjectCount(); ++k) {
      const sim::PlacedObject o = s_.environment.ObjectAt(k, r.t);
      const control::KnownObject obj = ToKnown(o.name, o.shape, o.T_world_object);
      for (size_t l = 0; l < truth_surface_->link_surfaces().size(); ++l) {
        for (const Eigen::Vector3d& p : truth_surface_->link_surfaces()[l].points) {
          row.true_distance_m = std::min(row.true_distance_m, obj.SignedDistance(poses[l] * p));
        }
      }
    }
  }
  const double applied = s_.safety.enabled ? decision.speed_scale : 1.0;

  if (controller_) {
    control::ServoInput in;
    in.time = r.t;
    in.feedback = fb;
    in.has_estimate = std::isfinite(r.estimate_time);
    in.q_estimate = r.q_stale;
    in.q_std = r.q_std_stale;  // the estimate's own (its age is compensated by the encoders)
    in.estimate_time = std::isfinite(r.estimate_time) ? r.estimate_time : r.t;
    in.lost = r.lost;
    in.speed_scale = applied;
    const control::ServoCommand cmd = controller_->Update(in);
    robot_.Send(cmd.reference);
    row.servo_state = control::ServoStateName(cmd.state);
    row.speed_scale = cmd.speed_scale;
    row.q_reference = cmd.reference.q;
    row.tcp_error_m =
        (ForwardKinematics(s_.robot, row.q_true)[static_cast<size_t>(tcp_link_)].translation() -
         tcp_target_)
            .norm();
  } else {
    // The trajectory's clock at the speed scale, braking from full speed to rest in
    // stopping_time_s.
    tau_ += scale_ * (r.t - t_);
    t_ = r.t;
    const double step =
        (1.0 / s_.cameras.front().rate_hz) / std::max(1e-3, s_.safety.separation.stopping_time_s);
    scale_ = std::clamp(applied, scale_ - step, scale_ + step);
    row.servo_state = "trajectory";
    row.speed_scale = scale_;
    row.q_reference = s_.trajectory->Position(tau_);
  }
  rows_.push_back(std::move(row));
}

std::vector<ClosedLoopRow> OpenLoopBaseline(const Scenario& s) {
  std::vector<ClosedLoopRow> rows;
  if (!s.servo) return rows;
  control::ServoConfig open = *s.servo;
  open.enabled = false;
  control::ServoController controller(s.tracker_robot, open);
  const Eigen::VectorXd start = s.trajectory->Position(0);
  controller.Reset({0.0, start, Eigen::VectorXd::Zero(s.robot.dof())});
  SimRobot robot(s.robot, Offset(s), start);
  sim::WorldPlayback world(s.robot, s.environment, robot.Reference(), s.physics);
  const int tcp = TcpLink(s.robot);
  const Eigen::Vector3d target = TcpTarget(s, controller, tcp);
  const double rate = s.cameras.front().rate_hz;
  const long frames = static_cast<long>(std::floor(s.duration_s * rate + 1e-9)) + 1;
  for (long k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / rate;
    const sim::JointState state = world.AdvanceTo(t);
    robot.Observe(&state);
    control::ServoInput in;
    in.time = t;
    in.feedback = robot.Read();
    const control::ServoCommand cmd = controller.Update(in);
    robot.Send(cmd.reference);
    ClosedLoopRow row;
    row.t = t;
    row.servo_state = control::ServoStateName(cmd.state);
    row.q_reference = cmd.reference.q;
    row.q_true = WithSag(s, state.q);
    row.max_joint_speed = state.qd.cwiseAbs().maxCoeff();
    row.tcp_error_m =
        (ForwardKinematics(s.robot, row.q_true)[static_cast<size_t>(tcp)].translation() - target)
            .norm();
    rows.push_back(std::move(row));
  }
  return rows;
}

double SettlingTime(const std::vector<ClosedLoopRow>& rows, double band) {
  double settled = std::numeric_limits<double>::quiet_NaN();
  for (const ClosedLoopRow& r : rows) {
    if (!(r.tcp_error_m <= band)) {
      settled = std::numeric_limits<double>::quiet_NaN();
    } else if (std::isnan(settled)) {
      settled = r.t;
    }
  }
  return settled;
}

}  // namespace armsight::harness
