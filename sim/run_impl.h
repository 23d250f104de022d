#pragma once
// sim/run_impl.h - the closed loop for one airframe type (instantiated per header in
// airframes.cc). Not part of the public API; use RunScenario (run.h).
#include <cmath>
#include <algorithm>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include "ftc_runtime.h"
#include "sim/run.h"

namespace ftc::sim {

/// Flies the airframe values `values` (a header type's AF{} or an ftc::AirframeData) named
/// `name`; the scenario's airframe name is not used.
template <typename AF>
RunResult RunWithValues(const Scenario& sc, const RunOptions& opt, const AF& values,
                        const std::string& name) {
  constexpr int N = AF::kNumRotors;
  const AirframeParams af = AirframeParams::From(values, name);
  PlantOptions po;
  po.mass_scale = sc.mass_scale;
  for (int k = 0; k < 3; ++k) po.inertia_scale[k] = sc.inertia_scale[k];
  po.motor_dynamics = sc.motor_dynamics;
  po.tau_up = sc.motor_tau_up_s;
  po.tau_down = sc.motor_tau_down_s;
  Plant plant(af, po);

  const int dec = sc.control_decimation();
  const double h = sc.step_s;
  ControllerConfig<double> cfg;
  cfg.dt = h * dec;
  cfg.mrac_enabled = sc.controller == ControllerKind::kFtcMrac;
  if (sc.controller == ControllerKind::kNominal) {
    cfg.fdd = FddMode::kExternal;  // LAE stays 0: gains at LVE = 0, nominal allocation
  } else {
    switch (sc.fdd) {
      case FddSource::kRuntime: cfg.fdd = FddMode::kSpeedResidual; break;
      case FddSource::kTskf: cfg.fdd = FddMode::kTskf; break;
      case FddSource::kTrueLae: cfg.fdd = FddMode::kExternal; break;
    }
  }
  const bool feed_true_lae =
      sc.controller != ControllerKind::kNominal && sc.fdd == FddSource::kTrueLae;
  // The controller is large (filters, MRAC matrices): keep it off the stack.
  auto ctl = std::make_unique<Controller<double, AF>>(values, cfg);
  const GainSchedule<double, AF> sched(values);

  double p0[3];
  double yaw0 = sc.reference.yaw;
  sc.reference.At(0.0, p0);
  if (sc.has_initial) {
    for (int k = 0; k < 3; ++k) p0[k] = sc.initial_position[k];
    yaw0 = sc.initial_yaw;
  }
  plant.SetHover(p0, yaw0);

  std::mt19937_64 rng(sc.noise.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto noise = [&](double sigma) { return sc.noise.enabled && sigma > 0.0 ? sigma * gauss(rng) : 0.0; };

  VehicleState<double> meas{};
  double wmeas[N];
  auto measure = [&] {
    const PlantState& x = plant.state();
    for (int k = 0; k < 3; ++k) {
      meas.pos[k] = x.pos[k] + noise(sc.noise.position_m);
      meas.vel[k] = x.vel[k] + noise(sc.noise.velocity_mps);
      meas.euler[k] = x.euler[k] + noise(sc.noise.attitude_rad);
      meas.rates[k] = x.rates[k] + noise(sc.noise.rate_radps);
    }
    for (int i = 0; i < N; ++i) wmeas[i] = std::fmax(0.0, x.w[i] + noise(sc.noise.rotor_speed_radps));
  };
  measure();
  ctl->reset(meas);

  RunResult res;
  res.scenario = sc.name;
  res.airframe = name;
  res.controller = ControllerName(sc.controller);
  res.fdd = sc.controller == ControllerKind::kNominal ? "none" : FddName(sc.fdd);
  res.num_rotors = N;
  Metrics& m = res.metrics;
  m.fault_time_s = sc.FirstFaultTime();
  const double t_last_fault = sc.LastFaultTime();

  const long steps = std::lround(sc.duration_s / h);
  if (opt.keep_log) res.log.reserve(static_cast<std::size_t>(steps / std::max(1, opt.log_every) + 2));
  typename Controller<double, AF>::Cmd cmd = ctl->hover_command();
  Status st;
  double lae[kMaxRotors] = {};
  double cmd_speed[kMaxRotors] = {};
  double sum_e2 = 0.0, sum_c2 = 0.0;
  long n_after = 0;
  double last_exceed = -1.0;  // last time (>= t_last_fault) the error exceeded the tolerance
  double e = 0.0;
  double min_cos_tilt = 2.0;  // above any cosine: the first step sets the maximum tilt

  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    const PlantState& x = plant.state();
    // Metrics at t.
    double pr[3];
    sc.reference.At(t, pr);
    // Tilt: acos is decreasing, so the maximum tilt (and a tilt past 90 deg, which can only be
    // a new maximum) needs acos only when cos(tilt) reaches a new minimum.
    const double cos_tilt = plant.cos_tilt();  // = cos(phi) cos(theta) as in TiltAngle
    double tilt = 0.0;
    if (cos_tilt < min_cos_tilt) {
      min_cos_tilt = cos_tilt;
      tilt = TiltFromCos(cos_tilt);
      m.max_tilt_deg = std::fmax(m.max_tilt_deg, tilt * 180.0 / std::numbers::pi);
    }
    e = std::sqrt((x.pos[0] - pr[0]) * (x.pos[0] - pr[0]) + (x.pos[1] - pr[1]) * (x.pos[1] - pr[1]) +
                  (x.pos[2] - pr[2]) * (x.pos[2] - pr[2]));
    bool finite = std::isfinite(e) && std::isfinite(cos_tilt);
    for (int kk = 0; kk < 3; ++kk) finite = finite && std::isfinite(x.rates[kk]) && std::isfinite(x.vel[kk]);
    if (t >= m.fault_time_s) {
      const double c = sc.reference.ContourError(x.pos);
      sum_e2 += e * e;
      sum_c2 += c * c;
      ++n_after;
      m.max_position_error_m = std::fmax(m.max_position_error_m, e);
      m.max_contour_error_m = std::fmax(m.max_contour_error_m, c);
    }
    if (t >= t_last_fault && !(e <= sc.recovery_tolerance_m)) last_exceed = t;
    m.simulated_s = t;
    if (!finite) {
      m.crashed = true;
      m.crash_reason = "diverged";
    } else if (x.pos[2] < 0.0) {
      m.crashed = true;
      m.crash_reason = "ground";
    } else if (tilt > 0.5 * std::numbers::pi) {
      m.crashed = true;
      m.crash_reason = "tilt";
    }
    if (m.crashed) {
      m.crash_time_s = t;
      break;
    }
    if (k == steps) break;

    // True faults over [t, t + h).
    sc.LaeAt(t, N, lae);
    // Controller every `dec` plant steps, on the (noisy) measurements.
    if (k % dec == 0) {
      measure();
      Reference<double> r{{pr[0], pr[1], pr[2]}, sc.reference.yaw};
      if (feed_true_lae) {
        double l[N];
        for (int i = 0; i < N; ++i) l[i] = lae[i];
        ctl->set_external_lae(l);
      }
      st = ctl->step(meas, r, wmeas, cmd);
      ++m.control_steps;
      if (!st.ok()) ++m.step_errors;
      for (int i = 0; i < N; ++i) cmd_speed[i] = cmd.rotor_speed[i];
    }
    if (opt.keep_log && k % std::max(1, opt.log_every) == 0) {
      LogRow& row = res.log.emplace_back();  // value-initialised (zeros), filled in place
      row.t = t;
      for (int kk = 0; kk < 3; ++kk) {
        row.pos[kk] = x.pos[kk];
        row.ref[kk] = pr[kk];
        row.euler[kk] = x.euler[kk];
        row.rates[kk] = x.rates[kk];
      }
      for (int i = 0; i < N; ++i) {
        row.thrust_cmd[i] = cmd.thrust[i];
        row.speed[i] = x.w[i];
        row.lae_true[i] = lae[i];
        row.lae_est[i] = cmd.lae[i];
      }
      for (int j = 0; j < 4; ++j) {
        row.lve[j] = cmd.lve[j];
        row.v[j] = cmd.virtual_input[j];
      }
      double lsched[4];
      const bool zero = sc.controller == ControllerKind::kNominal;
      for (int j = 0; j < 4; ++j) lsched[j] = zero ? 0.0 : cmd.lve[j];
      const LoopGains<double> g = sched.evaluate(lsched);
      row.gains[0] = g.kz;
      row.gains[1] = g.kphi;
      row.gains[2] = g.ktheta;
      row.gains[3] = g.kpsi;
      row.status = st.bits();
    }
    double f[3];
    sc.wind.ForceAt(t + 0.5 * h, f);
    plant.Step(cmd_speed, lae, f, h);
  }
  m.final_position_error_m = e;
  m.rms_position_error_m = n_after > 0 ? std::sqrt(sum_e2 / static_cast<double>(n_after)) : 0.0;
  m.rms_contour_error_m = n_after > 0 ? std::sqrt(sum_c2 / static_cast<double>(n_after)) : 0.0;
  const double t_end = m.simulated_s;
  m.recovered = !m.crashed && last_exceed < t_end - sc.recovery_hold_s + 0.5 * h &&
                e <= sc.recovery_tolerance_m;
  m.recovery_time_s = m.recovered ? std::fmax(0.0, last_exceed - t_last_fault)
                                  : std::numeric_limits<double>::quiet_NaN();
  if (m.recovered && last_exceed < 0.0) m.recovery_time_s = 0.0;
  return res;
}

/// The registry's entry point for a generated header type.
template <typename AF>
RunResult RunWithAirframe(const Scenario& sc, const RunOptions& opt) {
  return RunWithValues(sc, opt, AF{}, AF::kName);
}

}  // namespace ftc::sim
