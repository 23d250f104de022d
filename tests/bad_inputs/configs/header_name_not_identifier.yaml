# expect: line=3 key=name text="expected a C++ identifier"
# a header namespace that is no C++ identifier
name: bad-input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../../../models/airframes/quad_x.yaml
output:
  header: out/bad_input.hpp
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
