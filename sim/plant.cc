#include "sim/plant.h"

#include <algorithm>

namespace ftc::sim {

Plant::Plant(const AirframeParams& af, const PlantOptions& opt)
    : af_(af), opt_(opt), m_(af.mass * opt.mass_scale) {
  for (int k = 0; k < 3; ++k) I_[k] = af.inertia[k] * opt.inertia_scale[k];
  tau_up_ = opt.tau_up > 0.0 ? opt.tau_up : af.motor_tau;
  tau_down_ = opt.tau_down > 0.0 ? opt.tau_down : af.motor_tau;
  if (!(tau_up_ > 0.0) || !(tau_down_ > 0.0)) opt_.motor_dynamics = false;
}

double Plant::hover_speed() const { return std::sqrt(m_ * af_.gravity / (af_.n * af_.kt)); }

void Plant::SetHover(const double (&pos)[3], double yaw) {
  x_ = PlantState{};
  for (int k = 0; k < 3; ++k) x_.pos[k] = pos[k];
  x_.euler[2] = yaw;
  const double w = hover_speed();
  for (int i = 0; i < af_.n; ++i) x_.w[i] = w;
}

void Plant::Targets(const double* cmd, const double* lae, double* target) const {
  for (int i = 0; i < af_.n; ++i) {
    const double g = std::clamp(lae[i], 0.0, 1.0);
    double t = std::sqrt(1.0 - g) * cmd[i];
    if (!(t > 0.0)) t = 0.0;  // also catches NaN
    target[i] = std::min(t, af_.speed_max);
  }
}

void Plant::VirtualInputs(const double* w, double (&v)[4]) const {
  v[0] = v[1] = v[2] = v[3] = 0.0;
  for (int i = 0; i < af_.n; ++i) {
    const double ti = af_.kt * w[i] * w[i];
    for (int j = 0; j < 4; ++j) v[j] += af_.bca[j][i] * ti;
  }
}

void Plant::Derivative(const PlantState& x, const double* target, const double (&force)[3],
                       PlantState& dx) const {
  double v[4];
  VirtualInputs(opt_.motor_dynamics ? x.w : target, v);
  const double sph = std::sin(x.euler[0]), cph = std::cos(x.euler[0]);
  const double sth = std::sin(x.euler[1]), cth = std::cos(x.euler[1]);
  const double sps = std::sin(x.euler[2]), cps = std::cos(x.euler[2]);
  // (2): R_i/b [0 0 T] is T times the third row of R_b/i.
  const double bz[3] = {cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth};
  for (int k = 0; k < 3; ++k) {
    dx.pos[k] = x.vel[k];
    dx.vel[k] = (bz[k] * v[0] + force[k]) / m_;
  }
  dx.vel[2] -= af_.gravity;
  // (3) with diagonal inertia: I w' = -w x I w + M.
  const double p = x.rates[0], q = x.rates[1], r = x.rates[2];
  dx.rates[0] = ((I_[1] - I_[2]) * q * r + v[1]) / I_[0];
  dx.rates[1] = ((I_[2] - I_[0]) * p * r + v[2]) / I_[1];
  dx.rates[2] = ((I_[0] - I_[1]) * p * q + v[3]) / I_[2];
  // (1): Phi' = H(Phi) w.
  dx.euler[0] = p + (sph * q + cph * r) * sth / cth;
  dx.euler[1] = cph * q - sph * r;
  dx.euler[2] = (sph * q + cph * r) / cth;
  for (int i = 0; i < af_.n; ++i) {
    if (opt_.motor_dynamics) {
      const double tau = target[i] >= x.w[i] ? tau_up_ : tau_down_;
      dx.w[i] = (target[i] - x.w[i]) / tau;
    } else {
      dx.w[i] = 0.0;
    }
  }
}

namespace {
// y = x + a dx
void Axpy(const PlantState& x, double a, const PlantState& dx, int n, PlantState& y) {
  for (int k = 0; k < 3; ++k) {
    y.pos[k] = x.pos[k] + a * dx.pos[k];
    y.vel[k] = x.vel[k] + a * dx.vel[k];
    y.euler[k] = x.euler[k] + a * dx.euler[k];
    y.rates[k] = x.rates[k] + a * dx.rates[k];
  }
  for (int i = 0; i < n; ++i) y.w[i] = x.w[i] + a * dx.w[i];
}
}  // namespace

void Plant::Step(const double* cmd, const double* lae, const double (&force)[3], double h) {
  double target[kMaxRotors];
  Targets(cmd, lae, target);
  const int n = af_.n;
  if (!opt_.motor_dynamics)
    for (int i = 0; i < n; ++i) x_.w[i] = target[i];
  PlantState k1, k2, k3, k4, y;
  Derivative(x_, target, force, k1);
  Axpy(x_, 0.5 * h, k1, n, y);
  Derivative(y, target, force, k2);
  Axpy(x_, 0.5 * h, k2, n, y);
  Derivative(y, target, force, k3);
  Axpy(x_, h, k3, n, y);
  Derivative(y, target, force, k4);
  const double c = h / 6.0;
  for (int k = 0; k < 3; ++k) {
    x_.pos[k] += c * (k1.pos[k] + 2.0 * k2.pos[k] + 2.0 * k3.pos[k] + k4.pos[k]);
    x_.vel[k] += c * (k1.vel[k] + 2.0 * k2.vel[k] + 2.0 * k3.vel[k] + k4.vel[k]);
    x_.euler[k] += c * (k1.euler[k] + 2.0 * k2.euler[k] + 2.0 * k3.euler[k] + k4.euler[k]);
    x_.rates[k] += c * (k1.rates[k] + 2.0 * k2.rates[k] + 2.0 * k3.rates[k] + k4.rates[k]);
  }
  for (int i = 0; i < n; ++i) {
    x_.w[i] += c * (k1.w[i] + 2.0 * k2.w[i] + 2.0 * k3.w[i] + k4.w[i]);
    if (x_.w[i] < 0.0) x_.w[i] = 0.0;
  }
}

}  // namespace ftc::sim
