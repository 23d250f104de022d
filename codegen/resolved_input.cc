#include "codegen/resolved_input.h"

#include <algorithm>
#include <map>

#include "synth/io/json.h"

namespace ftc::codegen {
namespace {

using io::Json;

// Builds an object from a sorted map, so that keys come out sorted.
Json Sorted(std::map<std::string, Json> m) {
  Json o = Json::MakeObject();
  for (auto& [k, v] : m) o[k] = std::move(v);
  return o;
}

template <typename C>
Json Array(const C& c) {
  Json a = Json::MakeArray();
  for (double x : c) a.push_back(Json(x));
  return a;
}

Json AirframeJson(const airframe::Airframe& a) {
  Json inertia = Json::MakeArray();
  for (int r = 0; r < 3; ++r) {
    Json row = Json::MakeArray();
    for (int c = 0; c < 3; ++c) row.push_back(Json(a.inertia(r, c)));
    inertia.push_back(std::move(row));
  }
  Json rotors = Json::MakeArray();
  for (const auto& r : a.rotors) {
    rotors.push_back(Sorted({{"position", Array(r.position)},
                             {"spin", Json(r.spin == airframe::Spin::kCcw ? "ccw" : "cw")}}));
  }
  return Sorted({
      {"command_filter_tau", Json(a.command_filter_tau)},
      {"inertia", std::move(inertia)},
      {"mass", Json(a.mass)},
      {"moment_constant", Json(a.moment_constant)},
      {"moment_limit", Array(a.moment_limit)},
      {"motor_time_constant", Json(a.motor_time_constant)},
      {"mrac", Sorted({{"gamma", Array(a.mrac.gamma)},
                       {"projection_epsilon", Json(a.mrac.projection_epsilon)},
                       {"q", Array(a.mrac.q)},
                       {"theta_max", Json(a.mrac.theta_max)}})},
      {"rotor_speed_max", Json(a.rotor_speed_max)},
      {"rotor_thrust_max", Json(a.rotor_thrust_max)},
      {"rotor_thrust_min", Json(a.rotor_thrust_min)},
      {"rotors", std::move(rotors)},
      {"thrust_coefficient", Json(a.thrust_coefficient)},
  });
}

Json GainsJson(const control::GainSchedule& s) {
  std::map<std::string, Json> loops;
  for (const auto& l : s.loops) {
    Json rows = Json::MakeArray();
    for (const auto& c : l.coefficients) {
      Json row = Json::MakeArray();
      for (Eigen::Index i = 0; i < c.size(); ++i) row.push_back(Json(c(i)));
      rows.push_back(std::move(row));
    }
    loops[l.loop] = std::move(rows);
  }
  return Sorted(std::move(loops));
}

}  // namespace

std::string ResolvedInputText(const std::string& config_name, double gravity,
                              const airframe::Airframe& airframe,
                              const control::GainSchedule& gains) {
  return Sorted({{"airframe", AirframeJson(airframe)},
                 {"format", Json(1)},
                 {"gains", GainsJson(gains)},
                 {"gravity", Json(gravity)},
                 {"name", Json(config_name)}})
      .Dump();
}

}  // namespace ftc::codegen
