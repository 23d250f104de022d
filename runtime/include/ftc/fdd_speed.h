// ftc/fdd_speed.h - LAE from commanded against measured rotor speed (paper section 3.3).
//
// With T_i = k_T w_i^2 and a fault that scales the speed a rotor reaches for its command (the
// paper injects faults as weights on the speed commands, section 5.1), the thrust effectiveness
// of rotor i is (w_meas / w_cmd)^2, so
//   gamma_i,raw = 1 - (w_i,meas / w_i,model)^2 , clamped to [0, 1],
// where w_model is the commanded speed sqrt(u_i / k_T) passed through the first-order motor lag
// of the header (kMotorTimeConstant), so that a healthy rotor in a transient is not read as
// faulty. The raw value is low-pass filtered (time constant tau_filter) and is only updated while
// w_model >= min_speed (a rotor commanded near zero says nothing about its effectiveness).
// Non-finite measured speeds: that rotor's estimate is held and kNonFiniteMeasurement is set.
#pragma once

#include <cmath>

#include "ftc/status.h"

namespace ftc {

template <typename S, int N>
class SpeedResidualFdd {
 public:
  SpeedResidualFdd(S motor_tau, S filter_tau, S min_speed, S dt)
      : a_motor_(motor_tau > S(0) ? S(1) - std::exp(-dt / motor_tau) : S(1)),
        a_filter_(filter_tau > S(0) ? S(1) - std::exp(-dt / filter_tau) : S(1)),
        min_speed_(min_speed) {
    for (int i = 0; i < N; ++i) {
      model_[i] = S(0);
      gamma_[i] = S(0);
    }
  }

  void reset(const S (&speed)[N]) {
    for (int i = 0; i < N; ++i) {
      model_[i] = speed[i];
      gamma_[i] = S(0);
    }
  }

  /// cmd: speed commanded during the last period (rad/s); meas: measured speed now (rad/s).
  [[nodiscard]] Status update(const S (&cmd)[N], const S (&meas)[N]) {
    Status st;
    for (int i = 0; i < N; ++i) {
      model_[i] += a_motor_ * (cmd[i] - model_[i]);
      if (!std::isfinite(meas[i]) || !std::isfinite(cmd[i])) {
        st.set(StatusBit::kNonFiniteMeasurement);
        continue;
      }
      if (model_[i] < min_speed_) continue;
      const S ratio = meas[i] / model_[i];
      S g = S(1) - ratio * ratio;
      g = g < S(0) ? S(0) : (g > S(1) ? S(1) : g);
      gamma_[i] += a_filter_ * (g - gamma_[i]);
    }
    return st;
  }

  const S (&lae() const)[N] { return gamma_; }
  const S (&model_speed() const)[N] { return model_; }

 private:
  S a_motor_, a_filter_, min_speed_;
  S model_[N];
  S gamma_[N];
};

}  // namespace ftc
