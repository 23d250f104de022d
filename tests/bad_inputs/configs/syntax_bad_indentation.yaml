# expect: line=8 text="syntax error"
# YAML syntax: a key indented deeper than its siblings
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: z
     degree: 1
