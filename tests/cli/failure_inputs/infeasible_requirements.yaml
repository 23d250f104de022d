# Failure mode (a): the z loop of models/hexa.yaml under a hard pole region beyond the gain bounds
# (fast_poles_hard.yaml). Exit status 1, no file written.
name: infeasible
requirements: fast_poles_hard.yaml
airframe: ../../../models/airframes/firefly_npnpnp.yaml
synthesis: {starts: 1, seed: 1}
output: {header: infeasible.hpp, report: infeasible/report.json}
design_gammas: [0, 0.2, 0.4]              # where the fixed nominal loops are stable
loops:
  - name: z
    degree: 1
    initial: [[9.6, 4.4, 8.0]]          # K_0 free, from the nominal gains
  # The other loops are fixed at the paper's nominal gains (no free coefficient: certified only).
  - {name: x_pitch, degree: 0, fixed: [{power: 0, gains: [30.0, 17.7, 56.3, 9.9, 24.5]}]}
  - {name: y_roll, degree: 0, fixed: [{power: 0, gains: [-27.6, -15.4, 51.0, 9.3, -21.4]}]}
  - {name: psi, degree: 0, fixed: [{power: 0, gains: [5.1, 3.2, 3.2]}]}
