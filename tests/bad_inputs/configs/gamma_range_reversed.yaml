# expect: line=7 key=design_gammas.to text="'to' must be greater than 'from'"
# inconsistent limits: to below from
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas:
  from: 0.6
  to: 0.2
  count: 3
loops:
  - {name: z, degree: 1}
