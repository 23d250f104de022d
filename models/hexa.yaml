# The paper's design: four loops tuned on 17 faulty models each, gamma in [0, 0.8], against
# the requirements of Table 1. K_0 of every loop is fixed to the nominal gains (section 3.1):
# by pole placement of the paper's nominal x-pitch poles, and to the published nominal gains
# for the other loops (the paper gives no poles for them).
name: hexa
requirements: ../requirements/medium_multicopter.yaml
airframe: airframes/firefly_npnpnp.yaml
synthesis: {starts: 3, seed: 1, lexicographic_stages: 4}
output:
  header: ../generated/hexa.hpp
  report: ../out/hexa/report.json
gravity: 9.81
command_filter_tau: 0
motor_tau: 0.0125       # the rotors' speed lag (the airframe's motor_time_constant): the designs
                        # that model it fly better in every airframe's fault set (docs/designs.md)
design_gammas: {from: 0, to: 0.8, count: 17}
table_gammas: [0, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 1]
loops:
  - name: x_pitch
    degree: 2
    fixed:
      - power: 0
        nominal_poles: [-2.5, [-2.25, 3.85], [-2.25, -3.85], [-1.45, 1.65], [-1.45, -1.65]]
  - name: y_roll
    degree: 1
    fixed:
      - power: 0
        gains: [-27.6, -15.4, 51.0, 9.3, -21.4]
  - name: z
    degree: 1
    fixed:
      - power: 0
        gains: [9.6, 4.4, 8.0]
  - name: psi
    degree: 1
    fixed:
      - power: 0
        gains: [5.1, 3.2, 3.2]
