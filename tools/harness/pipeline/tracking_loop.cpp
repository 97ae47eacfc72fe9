#include "harness/pipeline/tracking_loop.hpp"

#include "tracker/estimate_prediction.hpp"

#include <limits>
#include <stdexcept>

namespace armsight::harness {

// Long (over ~80 lines) on purpose: the timing modes' loop (docs/architecture.md "Timing modes"):
// its clock, drop and publish rules read best in one place.
LoopResult RunTrackingLoop(sources::FrameSource& source, tracker::Tracker& tracker,
                           const Eigen::VectorXd& q0, const LoopOptions& o) {
  LoopResult out;
  // The estimate in force and the time of the frame set it was made from.
  tracker::TrackResult in_force;
  in_force.q = q0;
  in_force.q_std = Eigen::VectorXd::Zero(q0.size());
  double in_force_time = std::numeric_limits<double>::quiet_NaN();
  struct Pending {
    double finish;
    double time;  // the set's time stamp
    tracker::TrackResult result;
  };
  std::optional<Pending> pending;
  double busy_until = -std::numeric_limits<double>::infinity();
  long count = 0;
  auto truth = [&](long index, double t) { return o.truth ? o.truth(index, t) : std::nullopt; };
  // The estimate in force as used at `t` (+ use_delay_s in lockstep): predicted, and as it was.
  auto fill = [&](FrameRecord& row, double t_use) {
    const double age = t_use - in_force_time;
    const tracker::PredictedEstimate p =
        o.predict ? tracker::PredictEstimate(in_force, age, o.lower, o.upper)
                  : tracker::PredictedEstimate{in_force.q, in_force.q_std};
    row.q_est = p.q;
    row.q_std = p.q_std;
    row.q_stale = in_force.q;
    row.q_std_stale = in_force.q_std;
    row.age_s = std::isfinite(age) ? age : 0;
    row.estimate_time = in_force_time;
    row.lost = in_force.lost;
    row.unconfirmed = in_force.unconfirmed;
  };
  try {
    while (true) {
      if (o.stop && o.stop()) {
        out.stopped = true;
        break;
      }
      const std::optional<double> peek = o.realtime ? source.PeekTime() : std::nullopt;
      FrameRecord row;
      if (peek) {
        row.t = *peek;
        if (pending && pending->finish <= row.t + 1e-12) {
          in_force = std::move(pending->result);
          in_force_time = pending->time;
          pending.reset();
        }
        if (row.t + 1e-12 < busy_until) {  // the tracker is busy: pass over this set
          if (!source.Skip()) break;
          row.index = count++;
          row.dropped = true;
          row.q_true = truth(row.index, row.t);
          fill(row, row.t);
          out.records.push_back(row);
          if (o.on_record) o.on_record(out.records.back(), nullptr, nullptr);
          continue;
        }
      }
      std::optional<tracker::FrameSet> set = source.Next();
      if (!set) break;
      row.index = set->index >= 0 ? set->index : count;
      ++count;
      row.t = set->time;
      row.q_true = truth(row.index, row.t);
      std::optional<tracker::Prior> prior = o.prior ? o.prior(row.q_true) : std::nullopt;
      tracker::TrackResult r = tracker.Update(*set, prior ? &*prior : nullptr);
      row.tracker_ms = r.time_ms;
      row.iterations = r.iterations;
      row.residual_m = r.residual_m;
      row.inliers = r.inliers;
      row.points = r.points;
      row.converged = r.converged;
      row.no_observation = r.no_observation;
      row.update_lost = r.lost;
      if (o.realtime && peek) {
        busy_until = row.t + r.time_ms * 1e-3 * o.slowdown;
        pending = Pending{busy_until + o.latency_s, set->time, r};
        fill(row, row.t);
      } else {
        in_force = r;
        in_force_time = set->time;
        fill(row, row.t + o.use_delay_s);
      }
      out.records.push_back(row);
      if (o.on_record) o.on_record(out.records.back(), &*set, &r);
    }
  } catch (const std::exception& e) { out.error = e.what(); }
  return out;
}

}  // namespace armsight::harness
