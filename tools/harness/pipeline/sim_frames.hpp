#pragma once
/// @file Where the harness turns the simulator's output into the tracker's input: the scene posed
/// at the ground truth, and a captured camera frame as a tracker DepthFrame.

#include "harness/scenario/scenario.hpp"
#include "sim/cameras/camera_capture.hpp"
#include "sim/physics/world_playback.hpp"
#include "tracker/depth_frame.hpp"

namespace armsight::harness {

/// What the world's motors follow when nothing closes a loop: the trajectory, in the encoders'
/// terms, so the true motors run at it minus belief.robot.encoder_offset_deg (the trajectory itself
/// without an offset).
sim::ReferenceFn TrajectoryReference(const Scenario& scenario);

/// Poses the scene at sim time t with the robot at the truth: the motors' reference itself in
/// kinematic mode; in dynamic mode `state` (the world's last joint state, which the caller keeps
/// current) extrapolated with its joint velocity (sub-exposure instants around a frame).
sim::ScenePoser TruthPoser(const Scenario& scenario, sim::ReferenceFn reference,
                           const sim::JointState& state);
sim::ScenePoser TruthPoser(const Scenario& scenario,
                           const sim::JointState& state);  ///< TrajectoryReference
/// The true joint positions at sim time t, as TruthPoser poses them (the links' angles: with
/// compliant joints, belief.robot.joint_stiffness_nm_per_rad, sagged past the motors').
Eigen::VectorXd TruthAt(const Scenario& scenario, const sim::ReferenceFn& reference,
                        const sim::JointState& state, double t);
Eigen::VectorXd TruthAt(const Scenario& scenario, const sim::JointState& state,
                        double t);  ///< TrajectoryReference

/// The links' angles for the motors' angles `q_motor`: q_motor + the gravity sag
/// (robots/gravity.hpp) with compliant joints, else q_motor.
Eigen::VectorXd WithSag(const Scenario& scenario, const Eigen::VectorXd& q_motor);
/// The motors' angles (what encoders read) for the links' angles: the inverse of WithSag, by
/// fixed-point iteration (the sag changes little over a sag's distance).
Eigen::VectorXd WithoutSag(const Scenario& scenario, const Eigen::VectorXd& q_link);

/// The frame of camera `c` as the tracker sees it (depth, intrinsics, T_world_camera, time).
tracker::DepthFrame ToDepthFrame(const sim::CameraConfig& c, const sim::CapturedFrame& f);
/// The same, with what the tracker is told (`belief`: the camera's believed pose and
/// intrinsics) and the stamp `time` in place of the capture time.
tracker::DepthFrame ToDepthFrame(const sim::CameraConfig& c, const sim::CapturedFrame& f,
                                 const CameraBelief& belief, double time);

}  // namespace armsight::harness
