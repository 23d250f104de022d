# expect: line=8 key=uncertainty.search.initial text="initial must be corners or nominal"
# the first round's parameter points are named, not guessed
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
uncertainty: {mass: [0.8, 1.5], search: {initial: centre}}
