# expect: line=6 text="syntax error"
# YAML syntax: a flow list that is never closed (reported where the parser gives up)
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4
loops:
  - {name: z, degree: 1}
