# expect: line=4 key=airframe.mass file=../airframes/too_heavy_to_hover.yaml text="too heavy for the rotors"
# a config whose airframe file is too heavy to hover: reported at the mass in that file
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../airframes/too_heavy_to_hover.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
