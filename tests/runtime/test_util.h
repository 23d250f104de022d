// Shared helpers for the runtime tests: named tolerances (one per precision), the fixtures and
// the example's plant, and a closed-loop runner.
#pragma once

#include <cmath>

#include "fixtures/paper_hexa.hpp"
#include "fixtures/paper_quad.hpp"
#include "ftc_runtime.h"
#include "plant.h"

namespace ftc_test {

using Hexa = ftc_generated::paper_hexa::Airframe;
using Quad = ftc_generated::paper_quad::Airframe;

// Named tolerances. kTightD: identities evaluated in double on O(1..100) data.
constexpr double kTightD = 1e-12;
// kLooseD: results of factorisations / exponentials / long recursions in double.
constexpr double kLooseD = 1e-9;
// kTightF: single-precision arithmetic on O(1..100) data (about 100 ulp at 10).
constexpr double kTightF = 1e-4;

inline double D(double x) { return x; }
inline double D(float x) { return static_cast<double>(x); }

template <typename S>
struct Tol;
template <>
struct Tol<double> {
  static constexpr double tight = kTightD;
};
template <>
struct Tol<float> {
  static constexpr double tight = kTightF;
};

template <typename S, typename AF>
ftc::VehicleState<S> read(const ftc_example::Plant<AF>& p) {
  ftc::VehicleState<S> s{};
  for (int k = 0; k < 3; ++k) {
    s.pos[k] = static_cast<S>(p.pos[k]);
    s.vel[k] = static_cast<S>(p.vel[k]);
    s.euler[k] = static_cast<S>(p.eul[k]);
    s.rates[k] = static_cast<S>(p.w[k]);
  }
  return s;
}

struct RunResult {
  double max_err = 0, final_err = 0, rms_err = 0;
  unsigned errors = 0;
  bool within_limits = true;
  double lae_est[6] = {0, 0, 0, 0, 0, 0};
  double theta_diag[4] = {0, 0, 0, 0};
};

/// Closed loop: hover/track with a fault injected at t_fault. ref(t) gives the reference.
template <typename S, typename AF, typename RefFn>
RunResult run_closed_loop(const ftc::ControllerConfig<S>& cfg, ftc_example::Plant<AF>& plant,
                          const double (&fault)[AF::kNumRotors], double t_fault, double t_end,
                          RefFn ref) {
  constexpr int N = AF::kNumRotors;
  ftc::Controller<S, AF> ctl(cfg);
  ctl.reset(read<S>(plant));
  ftc::Command<S, N> cmd{};
  RunResult res;
  const double dt = D(cfg.dt);
  const int steps = static_cast<int>(t_end / dt + 0.5);
  double sum2 = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    if (t >= t_fault)
      for (int i = 0; i < N; ++i) plant.lae[i] = fault[i];
    double r[4];
    ref(t, r);
    const ftc::Reference<S> rr{{static_cast<S>(r[0]), static_cast<S>(r[1]), static_cast<S>(r[2])},
                               static_cast<S>(r[3])};
    S speed[N];
    for (int i = 0; i < N; ++i) speed[i] = static_cast<S>(plant.speed[i]);
    const ftc::Status st = ctl.step(read<S>(plant), rr, speed, cmd);
    if (!st.ok()) ++res.errors;
    double w[N];
    for (int i = 0; i < N; ++i) {
      w[i] = D(cmd.rotor_speed[i]);
      if (!(D(cmd.thrust[i]) >= AF::kRotorThrustMin - 1e-6 &&
            D(cmd.thrust[i]) <= AF::kRotorThrustMax + 1e-6))
        res.within_limits = false;
    }
    plant.advance(w, dt);
    const double e = std::sqrt((plant.pos[0] - r[0]) * (plant.pos[0] - r[0]) +
                               (plant.pos[1] - r[1]) * (plant.pos[1] - r[1]) +
                               (plant.pos[2] - r[2]) * (plant.pos[2] - r[2]));
    if (!(e <= res.max_err)) res.max_err = e;  // NaN propagates as "large"
    sum2 += e * e;
    res.final_err = e;
  }
  res.rms_err = std::sqrt(sum2 / steps);
  for (int i = 0; i < N && i < 6; ++i) res.lae_est[i] = D(cmd.lae[i]);
  for (int i = 0; i < 4; ++i) res.theta_diag[i] = D(ctl.mrac().theta()[i][i]);
  return res;
}

}  // namespace ftc_test
