#include "harness/outputs/closed_loop_outputs.hpp"

#include "harness/outputs/plot.hpp"
#include "harness/outputs/run_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace armsight::harness {

namespace {

constexpr double kDeg = 180 / M_PI;
constexpr double kAtRest = 0.5 / kDeg;  ///< rad/s: every joint slower than this is at rest

nlohmann::ordered_json Num(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  const double p = std::pow(10.0, digits);
  return std::round(v * p) / p;
}

nlohmann::ordered_json RunFigures(const Scenario& s, const std::vector<ClosedLoopRow>& rows,
                                  const Eigen::VectorXd& target) {
  nlohmann::ordered_json j;
  if (rows.empty()) return j;
  double sum = 0;
  for (const ClosedLoopRow& r : rows) sum += r.tcp_error_m * r.tcp_error_m;
  j["final_tcp_error_mm"] = Num(rows.back().tcp_error_m * 1e3, 3);
  j["rms_tcp_error_mm"] = Num(std::sqrt(sum / rows.size()) * 1e3, 3);
  std::vector<nlohmann::ordered_json> joints;
  for (Eigen::Index k = 0; k < target.size(); ++k)
    joints.push_back(Num((rows.back().q_true[k] - target[k]) * kDeg, 4));
  j["final_joint_error_deg"] = joints;
  j["settling_time_s"] = Num(SettlingTime(rows, s.settle_band_m), 3);
  std::map<std::string, int> states;
  for (const ClosedLoopRow& r : rows) ++states[r.servo_state];
  nlohmann::ordered_json st = nlohmann::ordered_json::object();
  for (const auto& [name, n] : states) st[name] = n;
  j["cycles"] = st;
  return j;
}

double Finite(double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN(); }

}  // namespace

nlohmann::ordered_json ServoSummary(const Scenario& s, const ClosedLoop& loop,
                                    const std::vector<ClosedLoopRow>& open_loop) {
  nlohmann::ordered_json j;
  const Eigen::VectorXd& target = loop.target();
  std::vector<double> deg;
  for (Eigen::Index k = 0; k < target.size(); ++k)
    deg.push_back(std::round(target[k] * kDeg * 1e6) / 1e6);
  j["target_deg"] = deg;
  j["target_tcp_m"] = {Num(loop.tcp_target().x(), 6), Num(loop.tcp_target().y(), 6),
                       Num(loop.tcp_target().z(), 6)};
  j["tcp_link"] = s.robot.links[static_cast<size_t>(loop.tcp_link())].name;
  j["enabled"] = s.servo->enabled;
  j["settle_band_mm"] = s.settle_band_m * 1e3;
  j["servoed"] = RunFigures(s, loop.rows(), target);
  j["open_loop"] = RunFigures(s, open_loop, target);
  return j;
}

nlohmann::ordered_json SafetySummary(const Scenario& s, const ClosedLoop& loop,
                                     const std::vector<sim::ContactEvent>& onsets) {
  nlohmann::ordered_json j;
  j["enabled"] = s.safety.enabled;
  const auto& rows = loop.rows();
  int stops = 0, stop_cycles = 0, slow_cycles = 0;
  double min_measured = INFINITY, min_true = INFINITY, min_true_t = NAN;
  double entry = NAN, zone = NAN, detected = NAN, stop_cmd = NAN, stopped = NAN;
  std::string prev = "clear";
  const auto& box = s.safety.obstacles.workspace;
  for (const ClosedLoopRow& r : rows) {
    if (r.safety_state == "stop") {
      ++stop_cycles;
      if (prev != "stop") {
        ++stops;
        if (std::isnan(stop_cmd)) stop_cmd = r.t;
      }
    }
    if (r.safety_state == "slow") ++slow_cycles;
    prev = r.safety_state;
    min_measured = std::min(min_measured, r.distance_m);
    if (r.true_distance_m < min_true) {
      min_true = r.true_distance_m;
      min_true_t = r.t;
    }
    if (std::isnan(detected) && std::isfinite(r.distance_m)) detected = r.t;
    if (std::isnan(zone) &&
        r.true_distance_m < r.protective_distance_m + s.safety.separation.slow_margin_m)
      zone = r.t;
    if (!std::isnan(stop_cmd) && std::isnan(stopped) && r.max_joint_speed < kAtRest) stopped = r.t;
  }
  // The person (a moving occluder) reaching into the monitored workspace: the point of the box
  // nearest its centre inside it, at a frame instant.
  const int first_occluder = static_cast<int>(s.environment.obstacles.size());
  for (const ClosedLoopRow& r : rows) {
    for (int k = first_occluder; k < s.environment.ObjectCount() && std::isnan(entry); ++k) {
      const sim::PlacedObject o = s.environment.ObjectAt(k, r.t);
      const Eigen::Vector3d c = o.T_world_object.translation();
      if (KnownObjectOf(o).SignedDistance(c.cwiseMax(box.min()).cwiseMin(box.max())) <= 0)
        entry = r.t;
    }
    if (!std::isnan(entry)) break;
  }
  const bool people = first_occluder < s.environment.ObjectCount();
  j["people"] = people;
  j["protective_stops"] = stops;
  j["false_stops"] = people ? 0 : stops;  // without a person every stop is a false one
  j["stop_cycles"] = stop_cycles;
  j["slow_cycles"] = slow_cycles;
  j["min_separation_m"] = {{"measured", Num(min_measured, 4)},
                           {"true", Num(min_true, 4)},
                           {"true_at_s", Num(min_true_t, 3)}};
  j["person_enters_workspace_s"] = Num(entry, 3);
  j["person_enters_protective_zone_s"] = Num(zone, 3);
  j["first_detection_s"] = Num(detected, 3);
  j["stop_command_s"] = Num(stop_cmd, 3);
  // Only a stop that was acted on brings the robot to rest.
  if (!s.safety.enabled) stopped = NAN;
  j["robot_at_rest_s"] = Num(stopped, 3);
  j["reaction_time_s"] = Num(stopped - zone, 3);
  // Contacts with people: Bullet's onsets between a robot link and a moving occluder.
  nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
  for (const sim::ContactEvent& e : onsets) {
    bool occluder = false;
    for (const auto& o : s.environment.occluders) occluder = occluder || o.name == e.body_b;
    if (occluder)
      contacts.push_back({{"t", Num(e.time, 4)},
                          {"link", e.body_a},
                          {"with", e.body_b},
                          {"depth_mm", Num(e.depth_m * 1e3, 2)}});
  }
  j["contacts_with_people"] = contacts.size();
  j["contacts"] = contacts;
  return j;
}

void WriteClosedLoopFiles(const std::string& out_dir, const Scenario& s, const ClosedLoop& loop,
                          const std::vector<ClosedLoopRow>& open_loop) {
  const std::string plots = out_dir + "/plots";
  const int dof = s.robot.dof();
  if (loop.servo() || !loop.rows().empty()) {
    std::ofstream f(out_dir + "/servo.csv");
    f << "t,state,speed_scale,tcp_error_mm";
    for (int k = 0; k < dof; ++k) f << ",q_ref_" << k + 1;
    for (int k = 0; k < dof; ++k) f << ",q_true_" << k + 1;
    if (!open_loop.empty()) f << ",open_loop_tcp_error_mm";
    f << "\n";
    for (size_t i = 0; i < loop.rows().size(); ++i) {
      const ClosedLoopRow& r = loop.rows()[i];
      f << FixedOrNan(r.t, 4) << "," << r.servo_state << "," << FixedOrNan(r.speed_scale, 4) << ","
        << FixedOrNan(r.tcp_error_m * 1e3, 4);
      for (int k = 0; k < dof; ++k) f << "," << FixedOrNan(r.q_reference[k] * kDeg, 5);
      for (int k = 0; k < dof; ++k) f << "," << FixedOrNan(r.q_true[k] * kDeg, 5);
      if (!open_loop.empty())
        f << ","
          << (i < open_loop.size() ? FixedOrNan(open_loop[i].tcp_error_m * 1e3, 4)
                                   : std::string("nan"));
      f << "\n";
    }
    if (!f) throw std::runtime_error("cannot write " + out_dir + "/servo.csv");
  }
  if (loop.servo()) {
    PlotSeries closed{"servoed (cameras in the loop)", {}, {}, {}},
        open{"open loop (encoders only)", {}, {}, {}};
    for (const ClosedLoopRow& r : loop.rows()) {
      closed.x.push_back(r.t);
      closed.y.push_back(r.tcp_error_m * 1e3);
    }
    for (const ClosedLoopRow& r : open_loop) {
      open.x.push_back(r.t);
      open.y.push_back(r.tcp_error_m * 1e3);
    }
    PlotOptions o;
    o.title = s.name + ": TCP error to the target";
    o.x_label = "t [s]";
    o.y_label = "TCP error [mm]";
    o.y_log = true;
    WriteLinePlot(plots + "/servo_tcp_error.png", {closed, open}, o);
  }
  if (loop.safety()) {
    std::ofstream f(out_dir + "/safety.csv");
    f << "t,state,speed_scale,distance_m,raw_distance_m,true_distance_m,protective_distance_m,time_"
         "to_contact_s,robot_speed_m_s,"
         "obstacle_points,closest_link\n";
    for (const ClosedLoopRow& r : loop.rows()) {
      f << FixedOrNan(r.t, 4) << "," << r.safety_state << "," << FixedOrNan(r.speed_scale, 4) << ","
        << FixedOrNan(r.distance_m, 4) << "," << FixedOrNan(r.raw_distance_m, 4) << ","
        << FixedOrNan(r.true_distance_m, 4) << "," << FixedOrNan(r.protective_distance_m, 4) << ","
        << FixedOrNan(r.time_to_contact_s, 3) << "," << FixedOrNan(r.robot_speed_m_s, 4) << ","
        << r.obstacle_points << "," << r.closest_link << "\n";
    }
    if (!f) throw std::runtime_error("cannot write " + out_dir + "/safety.csv");
    PlotSeries measured{"separation, measured", {}, {}, {}}, truth{"separation, true", {}, {}, {}},
        protective{"protective distance S_p", {}, {}, {}}, scale{"speed scale (x1 m)", {}, {}, {}};
    for (const ClosedLoopRow& r : loop.rows()) {
      for (PlotSeries* p : {&measured, &truth, &protective, &scale}) p->x.push_back(r.t);
      measured.y.push_back(Finite(r.distance_m));
      truth.y.push_back(Finite(r.true_distance_m));
      protective.y.push_back(r.protective_distance_m);
      scale.y.push_back(r.speed_scale);
    }
    PlotOptions o;
    o.title = s.name + ": separation between the robot and what it does not explain";
    o.x_label = "t [s]";
    o.y_label = "m";
    WriteLinePlot(plots + "/separation.png", {measured, truth, protective, scale}, o);
  }
}

std::string ClosedLoopReport(const Scenario& s, const nlohmann::ordered_json& servo,
                             const nlohmann::ordered_json& safety) {
  std::ostringstream f;
  const auto text = [](const nlohmann::ordered_json& v, int digits,
                       const std::string& none = "never") {
    return v.is_null() ? none : FixedOrNan(v.get<double>(), digits);
  };
  if (!servo.is_null()) {
    f << "## Visual servoing\n\n";
    f << "Target: joints [";
    for (size_t k = 0; k < servo["target_deg"].size(); ++k)
      f << (k ? ", " : "") << FixedOrNan(servo["target_deg"][k].get<double>(), 2);
    f << "]°, the TCP (`" << servo["tcp_link"].get<std::string>() << "`) at "
      << text(servo["target_tcp_m"][0], 4) << ", " << text(servo["target_tcp_m"][1], 4) << ", "
      << text(servo["target_tcp_m"][2], 4) << " m.";
    if (s.belief.robot.HasEncoderOffset()) {
      f << " The robot's encoders are off by [";
      for (Eigen::Index k = 0; k < s.belief.robot.encoder_offset.size(); ++k)
        f << (k ? ", " : "") << FixedOrNan(s.belief.robot.encoder_offset[k] * kDeg, 2);
      f << "]° (its controller does not know).";
    }
    if (s.belief.robot.joint_stiffness > 0) f << " Its joints sag under gravity.";
    f << "\n\n| | final TCP error [mm] | RMS TCP error [mm] | settling time (within "
      << FixedOrNan(s.settle_band_m * 1e3, 1) << " mm) [s] |\n|---|---|---|---|\n";
    for (const char* k : {"servoed", "open_loop"}) {
      const auto& r = servo[k];
      f << "| " << (std::string(k) == "servoed" ? "servoed" : "open loop") << " | "
        << text(r["final_tcp_error_mm"], 2) << " | " << text(r["rms_tcp_error_mm"], 2) << " | "
        << text(r["settling_time_s"], 2) << " |\n";
    }
    f << "\n![TCP error to the target](plots/servo_tcp_error.png)\n\n";
  }
  if (!safety.is_null()) {
    f << "## Collision awareness (speed and separation monitoring)\n\n";
    const bool on = safety["enabled"].get<bool>();
    f << (on ? "Safety on"
             : "Safety monitored only (`safety.enabled: false`): the robot is never slowed, the "
               "decisions are what the monitor would have done")
      << ". Protective stops: " << safety["protective_stops"].get<int>() << " ("
      << safety["stop_cycles"].get<int>() << " cycles "
      << (on ? "stopped, " : "it would have stopped, ") << safety["slow_cycles"].get<int>()
      << " slowed)";
    if (!safety["people"].get<bool>())
      f << "; no person in this scenario, so every stop is a false one";
    f << ". Minimum separation: measured "
      << text(safety["min_separation_m"]["measured"], 3, "none") << " m, true "
      << text(safety["min_separation_m"]["true"], 3, "none") << " m.\n\n";
    if (safety["people"].get<bool>()) {
      f << "The person enters the workspace at " << text(safety["person_enters_workspace_s"], 2)
        << " s and the protective zone at " << text(safety["person_enters_protective_zone_s"], 2)
        << " s; first detected at " << text(safety["first_detection_s"], 2) << " s; stop "
        << (on ? "commanded" : "due (not acted on)") << " at " << text(safety["stop_command_s"], 2)
        << " s";
      if (on) {
        f << "; robot at rest at " << text(safety["robot_at_rest_s"], 2)
          << " s (reaction time from entering the zone to rest: "
          << text(safety["reaction_time_s"], 2, "-") << " s)";
      }
      f << ".\n\n";
      f << "Contacts Bullet registered between the robot and a person: **"
        << safety["contacts_with_people"].get<size_t>() << "**";
      if (!safety["contacts"].empty()) {
        f << " (first at " << text(safety["contacts"][0]["t"], 3) << " s, "
          << safety["contacts"][0]["link"].get<std::string>() << " with "
          << safety["contacts"][0]["with"].get<std::string>() << ")";
      }
      f << ".\n\n";
    }
    f << "![separation](plots/separation.png)\n\n";
  }
  return f.str();
}

}  // namespace armsight::harness
