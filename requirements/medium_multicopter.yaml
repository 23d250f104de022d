# Design requirements for a medium-size multicopter: the seven requirements of Table 1 of
# Nguyen et al., "Universal adaptive fault-tolerant control of a multicopter UAV".
# Signals are those of the normalised loop models (synth/multicopter/loop_model.h):
#   r reference, y regulated output, u plant input (analysis point), d disturbance at the
#   actuator input, n noise on the measured output (both feedback paths), n_e noise on the
#   tracking-error measurement only, meas(k) the controller's measurement channels (analysis
#   points). Formulas and the readings below: docs/goals.md.
# Requirements 2, 4 and 6 use the readings under which the paper's published gains reproduce
# its Table 2 and Table 3 (tests/design/paper_tables_test.cc); the physical alternatives are
# given in the comments of each (the readings in force before: margins at u with all loops
# closed, noise n on both paths, the clamped overshoot mapping).
name: medium multicopter (paper Table 1)
requirements:
  - id: "1"
    description: tracking of x, y, z (response time 3 s, steady-state error < 0.01 %)
    type: tracking
    loops: [x_pitch, y_roll, z]
    from: r
    to: y
    response_time: 3
    dc_error: 1.0e-4
    peak_error: 1
    focus: [0, 0.1]          # "only restricted in the low frequency range [0, 0.1] rad/s"

  - id: "1psi"
    description: tracking of psi (response time 4 s, steady-state error < 0.01 %)
    type: tracking
    loops: [psi]
    from: r
    to: y
    response_time: 4
    dc_error: 1.0e-4
    peak_error: 1
    focus: [0, 0.1]

  - id: "2"
    description: overshoot 1 %
    type: overshoot
    from: r
    to: y
    max_percent: 1
    mapping: second_order    # systune's; `clamped` demands no peaking at all below 4.3 %

  - id: "3"
    description: closed-loop poles, damping > 0.6, decay rate > 1.5
    type: poles
    min_damping: 0.6
    min_decay: 1.5

  # Requirement 4 as the paper's numbers read it: its Table 2 value 0.6 is the goal's floor
  # alpha = 0.599 (12 dB), reached only where the measured loop transfer is lossless or zero;
  # with the rate feedback alone closed L = K_rate (1 - gamma) / s, which reproduces it. The
  # physical reading (all loops closed, `openings` removed) gives 1.3 to 1.7 on the paper's
  # gains (docs/goals.md, "Requirement 4").
  - id: "4"
    description: stability margins at the plant input with the rate loop alone closed, gain margin > 12 dB, phase margin > 45 deg
    type: margins
    loops: [x_pitch, y_roll]
    at: u
    openings: [meas(1), meas(2), meas(3), meas(5)]
    gain_margin_db: 12
    phase_margin_deg: 45

  - id: "4zpsi"
    description: stability margins at the plant input with the rate loop alone closed (z, psi), gain margin > 12 dB, phase margin > 45 deg
    type: margins
    loops: [z, psi]
    at: u
    openings: [meas(1), meas(3)]
    gain_margin_db: 12
    phase_margin_deg: 45

  - id: "5"
    description: disturbance rejection, frd([0.01 0.01 1], [0 0.1 1]) from the actuator input to the output
    type: gain
    from: d
    to: y
    max_gain: {gains: [0.01, 0.01, 1], frequencies: [0, 0.1, 1]}

  # Requirement 6: noise on the tracking-error measurement (the state feedback reads the
  # plant states), which reproduces the paper's 1.00; `from: n` (noise on both feedback paths)
  # gives 2.05 on the paper's gains.
  - id: "6"
    description: noise rejection, frd([1 1 1e-3 1e-4], [0 10 100 1000]) from tracking-error measurement noise to the output
    type: gain
    from: n_e
    to: y
    max_gain: {gains: [1, 1, 1.0e-3, 1.0e-4], frequencies: [0, 10, 100, 1000]}

  - id: "7"
    description: actuator effort, frd([0.05 0.5 5], [0 0.1 1]) from the reference to the plant input
    type: gain
    from: r
    to: u
    max_gain: {gains: [0.05, 0.5, 5], frequencies: [0, 0.1, 1]}
