# Failure mode (c), an optimiser that fails: every coefficient of the z loop is free and starts
# at K_0 = [9.6, 0.5, 8.0], where the closed loop s^3 + 0.5 s^2 + 9.6 s + 8 is unstable (Routh:
# 0.5 x 9.6 < 8).
# Run with `--starts 0 --max-evaluations 1` the inner solver stops after one evaluation per
# round and cannot leave the unstable start. Exit status 1, no file written. (With the default
# budget the same configuration is feasible: the failure is the optimiser's, not the problem's.)
name: optimiser_budget
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../../../models/airframes/firefly_npnpnp.yaml
synthesis: {starts: 2, seed: 1}
output: {header: optimiser_budget.hpp, report: optimiser_budget/report.json}
design_gammas: [0, 0.2, 0.4]              # where the fixed nominal loops are stable
loops:
  - name: z
    degree: 1
    initial: [[9.6, 0.5, 8.0]]
  # The other loops are fixed at the paper's nominal gains (no free coefficient: certified only).
  - {name: x_pitch, degree: 0, fixed: [{power: 0, gains: [30.0, 17.7, 56.3, 9.9, 24.5]}]}
  - {name: y_roll, degree: 0, fixed: [{power: 0, gains: [-27.6, -15.4, 51.0, 9.3, -21.4]}]}
  - {name: psi, degree: 0, fixed: [{power: 0, gains: [5.1, 3.2, 3.2]}]}
