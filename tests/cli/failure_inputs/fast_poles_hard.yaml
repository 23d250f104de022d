# Failure mode (a), infeasible requirements: a hard pole region no admissible gain reaches. The
# z loop's closed loop is s^3 + b K_zdot s^2 + b K_z s + b K_iz (b = 1 - gamma <= 1,
# synth/multicopter/loop_model.h); poles all with Re p < -40 need a product of magnitudes
# b K_iz > 40^3 = 64000, so K_iz > 64000, beyond the tuner's parameter bound 1e4
# (design/synthesis.h). Used by tests/cli/synthesize_failure_test.cc.
name: fast poles (hard, beyond the gain bounds)
requirements:
  - id: "hard_poles"
    description: decay > 40 1/s, damping > 0.5 (hard)
    type: poles
    loops: [z]
    hard: true
    min_damping: 0.5
    min_decay: 40
  - id: "effort"
    description: a soft goal to minimise
    type: gain
    loops: [z]
    from: r
    to: u
    max_gain: {gains: [0.05, 0.5, 5], frequencies: [0, 0.1, 1]}
