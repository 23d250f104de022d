# The paper's design with K_0 free (issue 4: "how far it gets when K_0 is free"): the same
# loops, degrees, models and requirements as models/hexa.yaml, every coefficient tuned,
# starting from the nominal gains. No header is written (no output section).
name: hexa_free_k0
requirements: ../../requirements/medium_multicopter.yaml
design_gammas: {from: 0, to: 0.8, count: 17}
synthesis: {starts: 3, seed: 1}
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
