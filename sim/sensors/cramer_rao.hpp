#pragma once
/// @file The Cramér–Rao lower bound of the joint angles for one frame set: the smallest standard
/// deviation any unbiased estimator can reach from those depth images, given the exact visible
/// geometry and the sensor model's per-pixel depth noise.
///
/// Model: pixel i sees the surface of link l(i) at depth z_i along its ray d_i = (x, y, 1), with
/// camera-frame normal n_i; its measured depth is z_i + e_i, e_i ~ N(0, sigma_i^2), independent
/// per pixel (as the sensor models draw it). A joint change dq moves the surface point by
/// J_i dq (J_i = d p / d q of that point, PointJacobian), which moves the depth the ray measures by
///
///     dz_i = g_i dq,   g_i = n_i^T J_i / (n_i^T d_i)                                   (1)
///
/// (the ray meets the displaced tangent plane). The Fisher information of the frame set is
///
///     F = sum_i w_i g_i^T g_i / sigma_i^2                                              (2)
///
/// with w_i the probability that the pixel returns a depth at all (structured light's oblique and
/// dark-surface dropout; 1 otherwise), and the bound is sigma_q_j >= sqrt((F^-1)_jj). A joint whose
/// column of F is (numerically) zero is unobservable: its bound is infinite. For N independent
/// frames of a still scene the bound is sqrt(F^-1 / N).
///
/// Not modelled: lateral noise (structured light), exposure smear, edge dropout, flying pixels,
/// quantisation as anything but a variance (q^2 / 12), and a moving robot (the Jacobians are
/// those of the frame's joint state).

#include "robots/robot_model.hpp"
#include "sim/render/depth_view.hpp"
#include "sim/sensors/sensor_model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace armsight::sim {

/// The standard deviation of the depth one pixel of `sensor` reports for a surface at depth z
/// (range r along the ray, incidence angle theta, albedo): structured light sigma_z = z^2
/// sigma_d / (f B) with the published disparity sigma (or Nguyen et al.'s axial sigma), at least
/// the quantisation's; ToF: TofSigma at the unmixed amplitude albedo cos(theta) / r^2. 0 for the
/// ideal sensor and for a model with its noise switched off and no quantisation.
double PixelDepthSigma(const SensorModel& sensor, double focal_px, double z_m, double range_m,
                       double theta_rad, double albedo);

/// The probability that the pixel returns a depth (the random dropouts the model applies).
double PixelReturnProbability(const SensorModel& sensor, double theta_rad, double albedo);

/// One camera's view of the frame set: its rendered truth (depth, normals, labels; camera
/// frame) and its sensor.
struct BoundView {
  const DepthView* truth = nullptr;
  const SensorModel* sensor = nullptr;
  /// Optional: the depth the sensor reported for this view (truth's pixels, 0 = none). With it,
  /// JointBound::sigma_returned is also computed, over the pixels that returned a depth, each
  /// with w = 1: the bound of the frame set as it was captured, with every dropout as it fell
  /// (the exposure's smear, depth edges, shadows, which (2)'s w does not model).
  const std::vector<float>* returned = nullptr;
};

struct JointBound {
  /// Per joint (model.q_joints order): the bound's standard deviation, rad (revolute) or m;
  /// +inf where the views do not observe the joint; 0 for noise-free views.
  Eigen::VectorXd sigma;
  Eigen::MatrixXd fisher;   ///< (2), 1/rad^2
  long pixels = 0;          ///< robot pixels that contributed
  bool noise_free = false;  ///< some view saw the robot without noise: no bound (sigma 0)
  /// Where some view has BoundView::returned: the bound over the robot pixels that returned a
  /// depth (views without `returned` add nothing to it), as `sigma` (size 0 otherwise), and the
  /// number of those pixels.
  Eigen::VectorXd sigma_returned;
  long pixels_returned = 0;
};

/// (1)-(2) for `robot` at joint state `q`, its base at T_world_base. Pixels whose label is not a
/// robot link (sim::kFirstLinkLabel + link index) are skipped.
JointBound JointCramerRao(const RobotModel& robot, const Eigen::VectorXd& q,
                          const Eigen::Isometry3d& T_world_base,
                          const std::vector<BoundView>& views);

}  // namespace armsight::sim
