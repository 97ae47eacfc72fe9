#pragma once
/// @file The robot part of the tracker's belief (a scenario's `belief.robot`; docs/reality_gap.md):
/// the scenario's robot is the true one the simulator renders, and the tracker is handed
///
///   belief:
///     robot:
///       model: ../robots/irb120            # another URDF (folder or file) as the tracker's model
///       link_error_mm: 1                   # every joint origin moved by exactly this (seeded)
///       joint_zero_error_deg: 0.3          # every revolute joint's zero off by exactly this
///       joint_stiffness_nm_per_rad: 20000  # compliant joints: the arm sags under gravity
///       encoder_offset_deg: [1.5, -2, 1, 0, 2, 0]   # the encoders' reading minus the motor's
///       unmodelled:                        # on the true robot, not in the tracker's model
///         - {name: cable_hose, link: link_2, shape: cylinder, radius: 0.015, length: 0.24,
///            xyz: [-0.05, 0.13, 0.13], rpy_deg: [0, 0, 0]}
///         - {name: payload, link: link_6, shape: box, size: [0.08, 0.1, 0.06], xyz: [0.04, 0, 0],
///            mass_kg: 1.5}                 # a payload: its mass joins the link's (the sag grows)
///
/// Kinematic errors are an uncalibrated robot: the real link lengths and joint zeros differ
/// from the nominal ones the tracker's model has. Unmodelled objects (cable bundles, a payload,
/// a tool the tracker does not know) are rendered with their link and move with it.

#include "config/yaml_reader.hpp"
#include "robots/robot_model.hpp"
#include "sim/world/environment.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace armsight::harness {

/// An object fixed to a link of the true robot that the tracker's model lacks.
struct Attachment {
  std::string name;
  std::string link;
  sim::Shape shape;
  Eigen::Isometry3d T_link_object = Eigen::Isometry3d::Identity();
  double mass_kg = 0;  ///< a payload's mass, at the object's origin (0: massless geometry)
};

/// A scenario's `belief.robot`.
struct RobotBelief {
  std::string model_path;           ///< "" = the scenario's robot (absolute path otherwise)
  double link_error_m = 0;          ///< YAML link_error_mm
  double joint_zero_error_rad = 0;  ///< YAML joint_zero_error_deg
  std::vector<Attachment> unmodelled;
  /// YAML joint_stiffness_nm_per_rad: compliant joints (0: rigid). The true links sag under
  /// gravity by tau / stiffness past their motors' angles (robots/gravity.hpp): the robot is
  /// rendered and scored at the sagged angles, while the encoders (tracker.prior) read the
  /// motors' (harness/pipeline/sim_frames.hpp, WithSag).
  double joint_stiffness = 0;
  /// rad per joint (empty: none): the robot's encoders read the true motor angle plus this, and
  /// its controller does not know it. Everything commanded (the trajectory, the servo's
  /// references) is in encoder terms, so the true joints are the command minus the offset: open
  /// loop the robot misses its target by it (docs/servo.md).
  Eigen::VectorXd encoder_offset;

  bool HasEncoderOffset() const { return encoder_offset.size() > 0 && !encoder_offset.isZero(0); }
  bool IsTruth() const {
    return model_path.empty() && link_error_m == 0 && joint_zero_error_rad == 0 &&
           unmodelled.empty() && joint_stiffness == 0 && !HasEncoderOffset();
  }
};

/// Reads `belief.robot` (absent node: the truth); `dir` resolves a relative model path; link
/// names are checked against `truth`. Errors name the key, file and line.
RobotBelief RobotBeliefFromYaml(const YAML::Node& node, const config::YamlReader& reader,
                                const std::string& dir, const RobotModel& truth);

/// The tracker's model: `model` (the scenario's robot, or belief.robot.model loaded) with the
/// seeded kinematic errors: joint i's origin moved by exactly link_error in a direction drawn
/// from (seed, i), and a revolute joint's zero turned by exactly joint_zero_error about its
/// axis, with a sign drawn likewise. Throws std::invalid_argument when `model`'s movable joints
/// are not `truth`'s (names and order), or it lacks truth's TCP link.
RobotModel BelievedRobot(const RobotBelief& belief, const RobotModel& truth, RobotModel model,
                         std::uint64_t seed);

/// `truth` with each unmodelled object's mesh merged into its link's visual and collision
/// geometry (so the renderer draws it and labels it as that link), and a payload's mass into the
/// link's inertial (mass, centre of mass, and its point-mass inertia about the new centre).
void AttachUnmodelled(const std::vector<Attachment>& unmodelled, RobotModel& truth);

/// summary.json's belief "robot": the model, the sizes, and per joint the believed origin's
/// offset (mm) and zero's offset (deg) from the truth.
nlohmann::ordered_json RobotBeliefSummary(const RobotBelief& belief, const RobotModel& truth,
                                          const RobotModel& believed);

}  // namespace armsight::harness
