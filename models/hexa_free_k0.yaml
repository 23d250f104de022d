# A second hexacopter design, an alternative to the paper's (models/hexa.yaml): the same
# loops, degrees, models and Table 1 requirements, but every coefficient free, K_0 included
# (the nominal behaviour changes), started from the nominal gains, with a bound on the control
# effort from position noise (requirements/control_effort.yaml) that K_0 free needs to stay out
# of saturation. docs/designs.md compares the two in flight.
name: hexa_free_k0
requirements: [../requirements/medium_multicopter.yaml, ../requirements/control_effort.yaml]
airframe: airframes/firefly_npnpnp.yaml
flight_reference: paper_hexa   # the paper's gains on this airframe
synthesis: {starts: 3, seed: 1, lexicographic_stages: 4}
output:
  header: ../generated/hexa_free_k0.hpp
  report: ../out/hexa_free_k0/report.json
gravity: 9.81
command_filter_tau: 0
design_gammas: {from: 0, to: 0.8, count: 17}
table_gammas: [0, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 1]
loops:
  - name: x_pitch
    degree: 2
    initial: [[30.0, 17.7, 56.3, 9.9, 24.5]]
  - name: y_roll
    degree: 1
    initial: [[-27.6, -15.4, 51.0, 9.3, -21.4]]
  - name: z
    degree: 1
    initial: [[9.6, 4.4, 8.0]]
  - name: psi
    degree: 1
    initial: [[5.1, 3.2, 3.2]]
