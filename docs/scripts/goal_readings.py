#!/usr/bin/env python3
"""Independent NumPy check of the readings of requirements 4 and 6 (docs/goals.md).

The paper's published x-pitch gains on the loop models of eq. (9) at gamma_M = 0, 0.4, 0.8:
  - requirement 4, alpha_target/2 * max_w ||2 S - I|| (balanced disk margin, 12 dB / 45 deg)
    with the loop broken at each measurement channel (x, xdot, theta, q, e_I) alone, at x and e_I
    together, at all five channels (MIMO, unscaled), and at the plant input u;
  - requirement 6, max_w |W2(jw) T(jw)| for noise on the tracking error only (T = -T_{r->y}).
Frequency grid: 8,000 log-spaced points over [1e-3, 1e4] rad/s. Run: python3 goal_readings.py
(needs numpy). Not part of the build or of the tests: the tests use ftcsynth's own evaluator.
"""
import numpy as np

G = 9.81
K0 = np.array([30.0, 17.7, 56.3, 9.9])
K1 = np.array([11.4, 17.4, 54.8, 12.2])
K2 = np.array([-6.6, -5.3, 46.3, 22.9])
GM = 10 ** (12 / 20)
ALPHA = 2 * (GM - 1) / (GM + 1)  # disk size for 12 dB (45 deg asks less)
W = np.logspace(-3, 4, 8000)


def plant(gamma):
    """States [x, xdot, theta, q, e_I], e_I' = -x (reference 0), input u."""
    a = np.zeros((5, 5))
    a[0, 1] = 1
    a[1, 2] = G
    a[2, 3] = 1
    a[4, 0] = -1
    b = np.zeros(5)
    b[3] = 1 - gamma
    return a, b


def gains(gamma):
    """u = Kf @ [x; e_I], the paper's u = -K x + K_i e_I."""
    k = K0 + K1 * gamma + K2 * gamma ** 2
    ki = 24.5 - 3 * gamma - 3.3 * gamma ** 2
    return np.r_[-k, ki]


def margin_at_channels(gamma, channels):
    a, b = plant(gamma)
    kf = gains(gamma)
    kc = kf.copy()
    kc[channels] = 0
    acl = a + np.outer(b, kc)
    m = len(channels)
    worst = 0.0
    for w in W:
        r = np.linalg.solve(1j * w * np.eye(5) - acl, b)
        loop = -np.outer(r[channels], kf[channels])  # negative-feedback convention
        s = np.linalg.inv(np.eye(m) + loop)
        worst = max(worst, np.linalg.norm(2 * s - np.eye(m), 2))
    return ALPHA / 2 * worst


def margin_at_u(gamma):
    a, b = plant(gamma)
    kf = gains(gamma)
    worst = 0.0
    for w in W:
        loop = -kf @ np.linalg.solve(1j * w * np.eye(5) - a, b)
        worst = max(worst, abs(2 / (1 + loop) - 1))
    return ALPHA / 2 * worst


def noise_on_tracking_error(gamma):
    a, b = plant(gamma)
    acl = a + np.outer(b, gains(gamma))
    br = np.zeros(5)
    br[4] = 1  # the reference (and n_e, with the opposite sign) enters e_I' only
    worst = 0.0
    for w in W:
        s = 1j * w
        t = np.linalg.solve(s * np.eye(5) - acl, br)[0]
        w2 = 1.25e6 * (s + 10) ** 3 / ((s + 1.25e5) * (s + 100) ** 2)
        worst = max(worst, abs(w2 * t))
    return worst


if __name__ == "__main__":
    names = ["x", "xdot", "theta", "q", "e_I"]
    for gamma in (0.0, 0.4, 0.8):
        row = {n: margin_at_channels(gamma, [j]) for j, n in enumerate(names)}
        row["x+e_I"] = margin_at_channels(gamma, [0, 4])
        row["all five"] = margin_at_channels(gamma, [0, 1, 2, 3, 4])
        row["u"] = margin_at_u(gamma)
        row["req 6 (n_e)"] = noise_on_tracking_error(gamma)
        print(gamma, {k: round(v, 3) for k, v in row.items()})
