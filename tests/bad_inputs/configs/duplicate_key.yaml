# expect: line=6 key=design_gammas text="duplicate key"
# a key given twice (YAML would keep one silently)
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
design_gammas: [0, 0.8]
loops:
  - {name: z, degree: 1}
