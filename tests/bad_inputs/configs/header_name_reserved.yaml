# expect: line=3 key=name text="expected a C++ identifier: reserved"
# a header namespace reserved to the implementation: refused when read, not after synthesis
name: __x
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../../../models/airframes/quad_x.yaml
output:
  header: out/reserved.hpp
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
