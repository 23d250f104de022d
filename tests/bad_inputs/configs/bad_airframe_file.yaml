# expect: line=4 key=airframe.mass file=../airframes/zero_mass.yaml text="mass must be > 0 kg"
# a good config whose airframe file is bad: the error names that file and its line
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../airframes/zero_mass.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
