# expect: line=5 key=airframe text="airframe file not found"
# an airframe file that does not exist
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: no_such_airframe.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
