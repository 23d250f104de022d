# expect: line=7 key=loops[0].name text="unknown loop"
# a loop the paper does not have
name: bad_input
requirements: ../../../requirements/medium_multicopter.yaml
design_gammas: [0, 0.4]
loops:
  - name: yaw
    degree: 1
