# expect: line=5 key=airframe text="expected an airframe mapping"
# an airframe given as a list
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: [quad_x]
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
