# expect: line=5 text="syntax error"
# YAML syntax: an alias to an anchor that does not exist
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: *gammas
loops:
  - {name: z, degree: 1}
