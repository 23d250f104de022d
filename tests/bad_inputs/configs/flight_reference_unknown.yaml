# expect: line=5 key=flight_reference text="the simulator has no such header"
# a flight reference that is no header of the simulator
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
flight_reference: paper_nowhere
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
