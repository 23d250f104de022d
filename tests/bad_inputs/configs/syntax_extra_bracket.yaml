# expect: line=5 text="syntax error"
# YAML syntax: a flow list closed twice
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]]
loops:
  - {name: z, degree: 1}
