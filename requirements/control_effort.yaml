# Control effort from position measurement noise: the proportional path of the outer loops,
# which the paper's Table 1 does not bound (its requirement 6 reads noise on the tracking error:
# docs/goals.md). With K_0 fixed the nominal gains keep this path small; with K_0 free nothing
# else stops the tuner from position and altitude gains of several hundred, which take the
# rotors into saturation after a fault (docs/designs.md). The bound is in the loop model's
# normalised units (virtual input per metre of position offset, rad/s^2/m or m/s^2/m) and is
# a fraction of a medium multicopter's authority: moment limits of about 2 N m on 0.035-0.05
# kg m^2 give about 45-60 rad/s^2, so 150 per m saturates the moments for an offset of 0.3-0.4 m
# and no less; a thrust margin of about 25 m/s^2 above hover gives 40 per m at 0.6 m.
name: control effort from position noise (with K_0 free)
requirements:
  - id: "8"
    description: effort from position noise, |T(n -> u)| <= 150 (rad/s^2 per m)
    type: gain
    loops: [x_pitch, y_roll]
    from: n
    to: u
    max_gain: {gains: [150, 150], frequencies: [0, 1000]}

  - id: "8z"
    description: effort from altitude noise, |T(n -> u)| <= 40 (m/s^2 per m)
    type: gain
    loops: [z]
    from: n
    to: u
    max_gain: {gains: [40, 40], frequencies: [0, 1000]}
