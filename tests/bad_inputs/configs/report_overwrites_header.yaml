# expect: line=8 key=output.report text="same path"
# report and header at the same path
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../../../models/airframes/quad_x.yaml
output:
  header: out/bad_input.hpp
  report: out/bad_input.hpp
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
