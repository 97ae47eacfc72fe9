#include "harness/tracking_loop.hpp"

#include <limits>
#include <stdexcept>

namespace armsight::harness {

LoopResult RunTrackingLoop(tracker::FrameSource& source, tracker::Tracker& tracker, const Eigen::VectorXd& q0,
                           const LoopOptions& o) {
  LoopResult out;
  Eigen::VectorXd estimate = q0;
  Eigen::VectorXd estimate_std = Eigen::VectorXd::Zero(q0.size());
  bool estimate_lost = false;
  bool estimate_unconfirmed = false;
  struct Pending {
    double finish;
    tracker::TrackResult result;
  };
  std::optional<Pending> pending;
  double busy_until = -std::numeric_limits<double>::infinity();
  long count = 0;
  auto truth = [&](long index, double t) { return o.truth ? o.truth(index, t) : std::nullopt; };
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
          estimate = pending->result.q;
          estimate_std = pending->result.q_std;
          estimate_lost = pending->result.lost;
          estimate_unconfirmed = pending->result.unconfirmed;
          pending.reset();
        }
        if (row.t + 1e-12 < busy_until) {  // the tracker is busy: pass over this set
          if (!source.Skip()) break;
          row.index = count++;
          row.dropped = true;
          row.q_true = truth(row.index, row.t);
          row.q_est = estimate;
          row.q_std = estimate_std;
          row.lost = estimate_lost;
          row.unconfirmed = estimate_unconfirmed;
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
        pending = Pending{busy_until + o.latency_s, r};
      } else {
        estimate = r.q;
        estimate_std = r.q_std;
        estimate_lost = r.lost;
        estimate_unconfirmed = r.unconfirmed;
      }
      row.q_est = estimate;
      row.q_std = estimate_std;
      row.lost = estimate_lost;
      row.unconfirmed = estimate_unconfirmed;
      out.records.push_back(row);
      if (o.on_record) o.on_record(out.records.back(), &*set, &r);
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace armsight::harness
