# expect: line=7 key=output.header text="names a folder"
# a header path that names a folder
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../../../models/airframes/quad_x.yaml
output:
  header: ../configs
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
