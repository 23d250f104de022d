# Design requirements for a medium-size multicopter: the seven requirements of Table 1 of
# Nguyen et al., "Universal adaptive fault-tolerant control of a multicopter UAV".
# Signals are those of the normalised loop models (synth/multicopter/loop_model.h):
#   r reference, y regulated output, u plant input (analysis point), d disturbance at the
#   actuator input, n measurement noise. Formulas: docs/goals.md.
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

  - id: "3"
    description: closed-loop poles, damping > 0.6, decay rate > 1.5
    type: poles
    min_damping: 0.6
    min_decay: 1.5

  - id: "4"
    description: stability margins at the plant input, gain margin > 12 dB, phase margin > 45 deg
    type: margins
    at: u
    gain_margin_db: 12
    phase_margin_deg: 45

  - id: "5"
    description: disturbance rejection, frd([0.01 0.01 1], [0 0.1 1]) from the actuator input to the output
    type: gain
    from: d
    to: y
    max_gain: {gains: [0.01, 0.01, 1], frequencies: [0, 0.1, 1]}

  - id: "6"
    description: noise rejection, frd([1 1 1e-3 1e-4], [0 10 100 1000]) from measurement noise to the output
    type: gain
    from: n
    to: y
    max_gain: {gains: [1, 1, 1.0e-3, 1.0e-4], frequencies: [0, 10, 100, 1000]}

  - id: "7"
    description: actuator effort, frd([0.05 0.5 5], [0 0.1 1]) from the reference to the plant input
    type: gain
    from: r
    to: u
    max_gain: {gains: [0.05, 0.5, 5], frequencies: [0, 0.1, 1]}
