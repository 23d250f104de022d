# expect: line=6 key=synthesis.restarts text="unknown key"
# unknown key in the synthesis section
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
synthesis:
  restarts: 3
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
