#pragma once
/// @file The joints' Cramér–Rao bound over a run (sim/sensors/cramer_rao.hpp, sampled on about 20
/// frame sets; SimFrameSource::SampleBoundEvery): summary.json's "cramer_rao", cramer_rao.csv and
/// plots/cramer_rao.png.

#include "harness/pipeline/bound_sample.hpp"
#include "harness/pipeline/frame_record.hpp"
#include "harness/outputs/plot.hpp"
#include "harness/outputs/run_outputs.hpp"
#include "harness/pipeline/scoring.hpp"
#include "sim/sensors/error_correlation.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace armsight::harness {

/// summary.json's "cramer_rao", per joint (degrees; null for an unobservable joint):
/// - per_frame_set_deg: the median over the sampled frame sets of the one-frame-set bound (null
///   when unobservable in at least half of them), and rms_over_bound, the run's RMS error over it;
/// - rms_deg: the RMS of the bound over the sampled frame sets, sqrt(mean σ²): the RMS error an
///   unbiased estimate from each frame set alone could reach at best over the run (null when
///   some sampled set leaves the joint unobservable), and rms_over_rms_bound, the run's RMS error
///   over it. On a moving robot the median hides the poses where a joint is hardly seen; the
///   RMS does not (a wrist that turns its flange away from every camera).
/// - returned_rms_deg: rms_deg's RMS of the bound over the robot pixels that returned a depth
///   (BoundSample::sigma_returned; null where some sampled set lacks it or leaves the joint
///   unobservable): what the frames as captured allowed, with every dropout (the exposure's
///   smear, depth edges) as it fell, which the expected bound does not model.
/// - measured_noise: the depth error the cameras actually produced on the robot in the sampled
///   sets (sim/sensors/error_correlation.hpp): pixels, error_sigma_mm, variance_ratio (kappa:
///   its variance over the bound's model variance), correlation_area_px (A: 1 for independent
///   pixels), correlation_1px / _3px (horizontal lags); and measured_rms_deg, rms_deg x
///   sqrt(kappa A): the bound from the error covariance as produced (the physical path's
///   matcher correlates it over its window), with rms_over_measured_bound (null without pixels
///   or model noise, e.g. ideal cameras).
/// The ratios are for the scored joints only (else null); below 1 takes more than one frame, as
/// the filter does on a still scene.
nlohmann::ordered_json BoundSummary(const std::vector<BoundSample>& bounds, const RunSummary& sum,
                                    const std::vector<int>& scored_joints,
                                    const sim::DepthErrorStats* errors = nullptr);

/// cramer_rao.csv: per sampled frame set, its time and index, the robot pixels the bound took
/// (a tracker that fits n of them can reach at best about bound·sqrt(pixels / n)), each joint's
/// bound and the estimate's error there, degrees:
/// `t,frame,pixels,bound_1..N,err_1..N,returned_pixels,returned_bound_1..N` ("inf" for an
/// unobservable joint; the error empty without truth). The returned_ columns are the bound over
/// the robot pixels that returned a depth in that frame set (BoundSample::sigma_returned: every
/// dropout as it fell, the exposure's smear and depth edges included; empty where not computed).
/// Throws std::runtime_error naming the file when it cannot be written.
void WriteBoundCsv(const std::string& path, const std::vector<BoundSample>& bounds,
                   const std::vector<FrameRecord>& records, const RunSummary& scores);

/// plots/cramer_rao.png: the bound of the scored joints over the sampled frame sets, log scale
/// (beside plots/joint_error.png: what the data allowed, where the tracker's error is). Writes
/// nothing (returns false) with fewer than two samples.
bool WriteBoundPlot(const std::string& dir, const std::vector<BoundSample>& bounds,
                    const std::vector<FrameRecord>& records, const std::vector<int>& scored_joints,
                    const PlotLabels& labels);

}  // namespace armsight::harness
