// plant.h - a small nonlinear multicopter plant for the example and the runtime tests
// (paper eqs. 1-4): rigid body with Euler angles, rotor speed lag and actuator faults.
//
//   Phi' = H(Phi) omega (1),  m p'' = m g + R_i/b [0 0 T]^T (2),  I w' = -w x I w + M (3),
//   [T L M N] = B_CA [T_1 .. T_n] (4),  T_i = k_T w_i^2,  w_i' = (s_i w_cmd,i - w_i) / tau_m
// A fault of LAE gamma_i scales rotor i's speed command by s_i = sqrt(1 - gamma_i) (so the thrust
// effectiveness is 1 - gamma_i), as the paper injects faults in section 5.1. mass_scale and
// inertia_scale make the true vehicle differ from the header's nominal one (paper case 3).
// Integration: explicit Euler with a fixed sub-step. Double precision, standard library only.
#pragma once

#include <cmath>

namespace ftc_example {

template <typename AF>
struct Plant {
  static constexpr int N = AF::kNumRotors;
  double pos[3] = {0, 0, 0}, vel[3] = {0, 0, 0}, eul[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  double speed[N] = {};
  double lae[N] = {};
  double mass_scale = 1.0, inertia_scale = 1.0;

  void set_hover_speed() {
    const double t = AF::kMass * mass_scale * AF::kGravity / N;
    for (int i = 0; i < N; ++i) speed[i] = std::sqrt(t / AF::kThrustCoefficient);
  }

  /// Advances by dt with the commanded rotor speeds held (sub-steps of at most h).
  void advance(const double (&cmd)[N], double dt, double h = 2.5e-4) {
    const int n = static_cast<int>(std::ceil(dt / h - 1e-9));
    for (int k = 0; k < n; ++k) substep(cmd, dt / n);
  }

  void substep(const double (&cmd)[N], double h) {
    const double m = AF::kMass * mass_scale;
    const double I[3] = {AF::kInertia[0] * inertia_scale, AF::kInertia[1] * inertia_scale,
                         AF::kInertia[2] * inertia_scale};
    double v[4] = {0, 0, 0, 0};
    for (int i = 0; i < N; ++i) {
      const double ti = AF::kThrustCoefficient * speed[i] * speed[i];
      for (int j = 0; j < 4; ++j) v[j] += AF::kBca[j][i] * ti;
    }
    const double cph = std::cos(eul[0]), sph = std::sin(eul[0]);
    const double cth = std::cos(eul[1]), sth = std::sin(eul[1]), tth = std::tan(eul[1]);
    const double cps = std::cos(eul[2]), sps = std::sin(eul[2]);
    const double acc[3] = {(cph * sth * cps + sph * sps) * v[0] / m,
                           (cph * sth * sps - sph * cps) * v[0] / m,
                           cph * cth * v[0] / m - AF::kGravity};
    const double dw[3] = {((I[1] - I[2]) * w[1] * w[2] + v[1]) / I[0],
                          ((I[2] - I[0]) * w[0] * w[2] + v[2]) / I[1],
                          ((I[0] - I[1]) * w[0] * w[1] + v[3]) / I[2]};
    const double deul[3] = {w[0] + sph * tth * w[1] + cph * tth * w[2], cph * w[1] - sph * w[2],
                            (sph * w[1] + cph * w[2]) / cth};
    for (int k = 0; k < 3; ++k) {
      pos[k] += h * vel[k];
      vel[k] += h * acc[k];
      eul[k] += h * deul[k];
      w[k] += h * dw[k];
    }
    for (int i = 0; i < N; ++i) {
      double target = std::sqrt(1.0 - lae[i]) * cmd[i];
      if (target > AF::kRotorSpeedMax) target = AF::kRotorSpeedMax;
      if (target < 0.0) target = 0.0;
      speed[i] += h * (target - speed[i]) / AF::kMotorTimeConstant;
    }
  }
};

}  // namespace ftc_example
