#pragma once
/// @file What a closed-loop run writes besides `run`'s usual files (docs/servo.md, docs/safety.md):
/// servo.csv (every control cycle: state, speed scale, the encoder reference, the true joints,
/// the TCP error to the target, and the open-loop baseline's), safety.csv (measured and true
/// separation, protective distance, time to contact, state), summary.json's `servo` and
/// `safety` objects, plots/servo_tcp_error.png, plots/separation.png and a report.md section.

#include "harness/pipeline/closed_loop.hpp"
#include "sim/physics/bullet_world.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace armsight::harness {

/// summary.json's "servo": target, both runs' final and RMS TCP error, final joint errors,
/// settling time (within `s.settle_band_m`), and how many cycles each state had.
nlohmann::ordered_json ServoSummary(const Scenario& s, const ClosedLoop& loop,
                                    const std::vector<ClosedLoopRow>& open_loop);
/// summary.json's "safety": stops, minimum separation (measured, true), the instants of the
/// person's entry, its detection, the stop command and the robot at rest, the reaction time,
/// and the contacts Bullet registered with the moving occluders (people).
nlohmann::ordered_json SafetySummary(const Scenario& s, const ClosedLoop& loop,
                                     const std::vector<sim::ContactEvent>& onsets);

/// servo.csv / safety.csv and the plots, into `out` (a run's folder; plots/ exists).
void WriteClosedLoopFiles(const std::string& out, const Scenario& s, const ClosedLoop& loop,
                          const std::vector<ClosedLoopRow>& open_loop);
/// The report.md section (markdown, with the plots) from the two summaries.
std::string ClosedLoopReport(const Scenario& s, const nlohmann::ordered_json& servo,
                             const nlohmann::ordered_json& safety);

}  // namespace armsight::harness
