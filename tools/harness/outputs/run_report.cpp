#include "harness/outputs/run_report.hpp"

#include "harness/outputs/run_outputs.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

/// The report's opening: what ran, and how many frames were tracked, dropped, lost or wrong.
void ReportHeader(std::ostream& f, const Scenario& s, const RunSummary& sum,
                  const std::string& tracker, double rate) {
  f << "# " << s.name << " — " << tracker << " tracker, "
    << (s.timing.realtime ? "realtime" : "lockstep") << " (seed " << s.seed << ")\n\n";
  f << "Scenario: `" << s.file << "`. " << s.cameras.size() << " camera(s):";
  for (const auto& c : s.cameras) f << " " << c.name << " (" << c.sensor.preset << ")";
  f << ". " << sum.frames << " frames at " << rate << " Hz, " << sum.frames_tracked << " tracked, "
    << sum.frames_dropped << " dropped, " << sum.frames_lost << " with the track lost ("
    << sum.lost_events << " lost event(s)), " << sum.frames_unconfirmed
    << " with a joint the data did not confirm; " << sum.frames_wrong_unflagged
    << " confidently wrong (a scored joint more than " << kWrongDeg << "° off without a flag).\n\n";
}

/// The gap between the truth and what the tracker was told (the scenario's belief: section).
void ReportBelief(std::ostream& f, const Scenario& s, const std::vector<CameraBelief>& resolved) {
  if (s.belief.IsTruth()) return;
  f << "The tracker was not told the truth (`belief:`):";
  for (size_t i = 0; i < resolved.size(); ++i) {
    const CameraIntrinsics& K = s.cameras[i].intrinsics;
    f << (i ? ";" : "") << " " << s.cameras[i].name << " pose "
      << FixedOrNan(resolved[i].pose_error_m * 1e3, 2) << " mm / "
      << FixedOrNan(resolved[i].pose_error_rad * 180 / M_PI, 3) << "° off, fx "
      << FixedOrNan((resolved[i].intrinsics.fx / K.fx - 1) * 100, 2) << " %, principal point "
      << FixedOrNan(std::hypot(resolved[i].intrinsics.cx - K.cx, resolved[i].intrinsics.cy - K.cy),
                    2)
      << " px, captures " << FixedOrNan(resolved[i].capture_delay_s * 1e3, 1) << " ms late";
    if (!resolved[i].calibration.empty()) f << " (pose from " << resolved[i].calibration << ")";
  }
  f << "; capture jitter " << FixedOrNan(s.belief.jitter_s * 1e3, 1) << " ms, latency "
    << FixedOrNan(s.belief.latency_s * 1e3, 1) << " ms, stamp jitter "
    << FixedOrNan(s.belief.stamp_jitter_s * 1e3, 1) << " ms.\n\n";
  if (const RobotBelief& rb = s.belief.robot; !rb.IsTruth()) {
    f << "The tracker's robot model: `" << (rb.model_path.empty() ? s.robot.source : rb.model_path)
      << "`, every joint origin " << FixedOrNan(rb.link_error_m * 1e3, 2)
      << " mm and every revolute joint's zero "
      << FixedOrNan(rb.joint_zero_error_rad * 180 / M_PI, 3) << "° off the true robot's";
    if (rb.joint_stiffness > 0)
      f << "; its joints compliant (" << FixedOrNan(rb.joint_stiffness, 0)
        << " N m/rad): the links sag under gravity";
    for (size_t i = 0; i < rb.unmodelled.size(); ++i) {
      f << (i ? ", " : "; not in it: ") << rb.unmodelled[i].name << " (on " << rb.unmodelled[i].link
        << ")";
    }
    f << ".\n\n";
  }
}

/// Per joint: the error against the Cramér–Rao bound, and what the bound is.
void ReportBoundTable(std::ostream& f, const fs::path& out, const Scenario& s,
                      const RunSummary& sum, const nlohmann::ordered_json& bound) {
  f << "| joint | RMS error [deg] | max error [deg] | Cramér–Rao bound, one frame set [deg] | RMS "
       "/ bound | the bound's RMS over the run [deg] | RMS / that | "
       "that RMS over the pixels returned [deg] | scored |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  const auto cell = [](const nlohmann::ordered_json& v, int digits) {
    return v.is_null() ? std::string("unobservable") : FixedOrNan(v.get<double>(), digits);
  };
  for (size_t j = 0; j < sum.joint_rms_deg.size(); ++j) {
    const bool sc = std::find(s.scored_joints.begin(), s.scored_joints.end(),
                              static_cast<int>(j)) != s.scored_joints.end();
    f << "| " << j + 1 << " | " << FixedOrNan(sum.joint_rms_deg[j], 3) << " | "
      << FixedOrNan(sum.joint_max_deg[j], 3) << " | " << cell(bound["per_frame_set_deg"][j], 4)
      << " | "
      << (bound["rms_over_bound"][j].is_null() ? std::string("-")
                                               : cell(bound["rms_over_bound"][j], 2))
      << " | " << cell(bound["rms_deg"][j], 4) << " | "
      << (bound["rms_over_rms_bound"][j].is_null() ? std::string("-")
                                                   : cell(bound["rms_over_rms_bound"][j], 2))
      << " | " << cell(bound["returned_rms_deg"][j], 4) << " | "
      << (sc ? "yes" : "no (not observable in this scenario)") << " |\n";
  }
  f << "\nThe bound (`sim/sensors/cramer_rao.hpp`, median over "
    << bound["frame_sets_sampled"].get<size_t>()
    << " sampled frame sets): the smallest standard deviation any unbiased estimate from one frame "
       "set can have, from the "
       "visible geometry and the sensor's per-pixel depth noise. A still scene averaged over N "
       "frames can reach bound / sqrt(N). "
       "Its RMS over the sampled frame sets is the RMS error the best estimate from each frame set "
       "alone would have over the run: "
       "on a moving robot it shows the poses where a joint is hardly seen, which the median hides "
       "(per frame set: `cramer_rao.csv`). "
       "The bound models the random dropouts by their probability; over the pixels that returned a "
       "depth (the next column) it "
       "is what the frames as captured allowed, with the exposure's smear and the depth edges' "
       "dropout as they fell.\n\n";
  const nlohmann::ordered_json& m = bound["measured_noise"];
  if (!m["variance_ratio"].is_null() && !m["correlation_area_px"].is_null()) {
    f << "The depth error as the cameras produced it on the robot (" << m["pixels"].get<long>()
      << " pixels of the sampled sets, `sim/sensors/error_correlation.hpp`): "
      << FixedOrNan(m["error_sigma_mm"].get<double>(), 2) << " mm RMS, "
      << FixedOrNan(m["variance_ratio"].get<double>(), 2)
      << " times the variance the bound assumes, correlated over "
      << FixedOrNan(m["correlation_area_px"].get<double>(), 1)
      << " pixels (1 = independent pixels). The bound from that error covariance, per joint "
         "[deg]:";
    for (size_t j = 0; j < bound["measured_rms_deg"].size(); ++j)
      f << (j ? ", " : " ") << cell(bound["measured_rms_deg"][j], 4);
    f << ".\n\n";
  }
  if (fs::exists(out / "plots" / "cramer_rao.png"))
    f << "![Cramér–Rao bound](plots/cramer_rao.png)\n\n";
}

/// The headline scores, and how old the estimates were when they were used.
void ReportScores(std::ostream& f, const RunSummary& sum, const nlohmann::ordered_json& stale,
                  int tracker_threads) {
  f << "\nMean joint RMS over scored joints: **" << FixedOrNan(sum.joint_rms_deg_mean, 3)
    << " deg**; TCP RMS **" << FixedOrNan(sum.tcp_rms_mm, 2) << " mm** (max "
    << FixedOrNan(sum.tcp_max_mm, 2) << " mm); tracker median "
    << FixedOrNan(sum.tracker_ms_median, 2) << " ms, p95 " << FixedOrNan(sum.tracker_ms_p95, 2)
    << " ms per update on this machine" << ThreadsNote(tracker_threads) << ".\n\n";
  if (stale["age_ms_mean"].get<double>() > 0) {
    // Realtime (or a latency): the estimate is used later than its frame was captured.
    f << "Estimates are used on average " << FixedOrNan(stale["age_ms_mean"].get<double>(), 1)
      << " ms after their frames; ";
    if (stale["predicted"].get<bool>()) {
      f << "scored predicted to that time by the tracker's motion model. As they finished "
           "(`stale_estimate`): mean joint RMS "
        << FixedOrNan(stale["joint_rms_deg_mean"].get<double>(), 3) << " deg, TCP RMS "
        << FixedOrNan(stale["tcp_rms_mm"].get<double>(), 2) << " mm.\n\n";
    } else {
      f << "scored as they finished (`timing.predict: false`).\n\n";
    }
  }
}

}  // namespace

void WriteRunReport(const fs::path& out, const Scenario& s,
                    const std::vector<CameraBelief>& resolved, const RunSummary& sum,
                    const std::string& tracker, double rate,
                    const std::vector<std::string>& overlay_files, const RunHealth& health,
                    const nlohmann::ordered_json& bound, const nlohmann::ordered_json& stale,
                    const std::string& closed_loop, int tracker_threads) {
  std::ofstream f(out / "report.md");
  ReportHeader(f, s, sum, tracker, rate);
  ReportBelief(f, s, resolved);
  if (health.degraded()) f << "**Degraded: this result cannot be trusted as a whole.**\n\n";
  for (const auto& w : health.warnings) f << "- warning: " << w << "\n";
  if (!health.warnings.empty()) f << "\n";
  ReportBoundTable(f, out, s, sum, bound);
  ReportScores(f, sum, stale, tracker_threads);
  f << "![joint error](plots/joint_error.png)\n\n![TCP error](plots/tcp_error.png)\n\n";
  if (fs::exists(out / "plots" / "tracker_ms.png"))
    f << "![tracker time](plots/tracker_ms.png)\n\n";
  f << closed_loop;
  bool ir_heading = false;
  for (const sim::CameraConfig& c : s.cameras) {
    const std::string preview = "ir/" + c.name + "_preview.png";
    if (!fs::exists(out / preview)) continue;
    if (!ir_heading)
      f << "## What the physical sensors saw (first frame; 16-bit originals in `ir/`)\n\n"
           "The infrared image each matcher matched (ToF: the amplitude at the middle modulation "
           "frequency), as read out: dots, speckle, shot and read noise.\n\n";
    ir_heading = true;
    f << "![" << c.name << " infrared](" << preview << ")\n\n";
  }
  f << "## Overlays (model at the estimate over the captured depth, as the paper's Fig. 1)\n\n";
  for (const auto& o : overlay_files) f << "![" << o << "](" << o << ")\n";
  if (!f) throw std::runtime_error("cannot write " + (out / "report.md").string());
}

}  // namespace armsight::harness
