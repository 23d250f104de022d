#include "synth/goals/requirement.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ftc::goals {

const char* GoalTypeName(GoalType type) {
  switch (type) {
    case GoalType::kTracking: return "tracking";
    case GoalType::kOvershoot: return "overshoot";
    case GoalType::kPoles: return "poles";
    case GoalType::kMargins: return "margins";
    case GoalType::kGain: return "gain";
  }
  return "?";
}

bool Requirement::AppliesTo(const std::string& loop) const {
  return loops.empty() || std::find(loops.begin(), loops.end(), loop) != loops.end();
}

double PeakGainForOvershoot(double overshoot_percent) {
  const double os = overshoot_percent / 100.0;
  const double l = std::log(os);
  const double zeta = -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  if (zeta >= 1.0 / std::numbers::sqrt2) return 1.0;
  return 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
}

double DiskSizeForMargins(double gain_margin_db, double phase_margin_deg) {
  const double gm = std::pow(10.0, gain_margin_db / 20.0);
  const double from_gm = 2.0 * (gm - 1.0) / (gm + 1.0);
  const double from_pm = 2.0 * std::tan(phase_margin_deg * std::numbers::pi / 360.0);
  return std::max(from_gm, from_pm);
}

}  // namespace ftc::goals
