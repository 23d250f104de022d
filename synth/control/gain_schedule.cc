#include "synth/control/gain_schedule.h"

#include "synth/base/check.h"

namespace ftc::control {

Eigen::RowVectorXd LoopGains::Evaluate(double gamma) const {
  FTC_CHECK(!coefficients.empty());
  Eigen::RowVectorXd k = coefficients.back();
  for (int j = degree() - 1; j >= 0; --j) k = k * gamma + coefficients[static_cast<std::size_t>(j)];
  return k;
}

const LoopGains* GainSchedule::Find(const std::string& loop) const {
  for (const auto& l : loops) {
    if (l.loop == loop) return &l;
  }
  return nullptr;
}

}  // namespace ftc::control
