# Failure mode (b), a model set no admissible gain surface stabilises: the z loop's K_0 is fixed
# to the negated nominal gains, so the nominal model (gamma = 0, where K(0) = K_0 whatever the
# free K_1) is unstable: positive feedback on the altitude integrator chain. The tuner can only
# move K_1, which does not act at gamma = 0. Exit status 1, no file written.
name: non_stabilisable
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../../../models/airframes/firefly_npnpnp.yaml
synthesis: {starts: 1, seed: 1}
output: {header: non_stabilisable.hpp, report: non_stabilisable/report.json}
design_gammas: [0, 0.2, 0.4]              # where the fixed nominal loops are stable
loops:
  - name: z
    degree: 1
    fixed: [{power: 0, gains: [-9.6, -4.4, -8.0]}]
  # The other loops are fixed at the paper's nominal gains (no free coefficient: certified only).
  - {name: x_pitch, degree: 0, fixed: [{power: 0, gains: [30.0, 17.7, 56.3, 9.9, 24.5]}]}
  - {name: y_roll, degree: 0, fixed: [{power: 0, gains: [-27.6, -15.4, 51.0, 9.3, -21.4]}]}
  - {name: psi, degree: 0, fixed: [{power: 0, gains: [5.1, 3.2, 3.2]}]}
