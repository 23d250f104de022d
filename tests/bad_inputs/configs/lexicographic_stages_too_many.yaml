# expect: line=6 key=synthesis.lexicographic_stages text="lexicographic_stages must be between 0 and 20"
# out of range: more lexicographic stages than the tuner allows
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
synthesis:
  lexicographic_stages: 21
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
