# expect: line=6 key=output.header text="a header needs an airframe"
# a header asked for without an airframe
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
output:
  header: out/bad_input.hpp
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
