# expect: line=6 key=flight_reference text="has 6 rotors, the airframe 4"
# a flight reference of another airframe: a hexacopter's gains for a quadrotor
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
airframe: ../../../models/airframes/quad_x.yaml
flight_reference: paper_hexa
design_gammas: [0, 0.4]
loops:
  - {name: z, degree: 1}
