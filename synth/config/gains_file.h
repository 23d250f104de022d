#pragma once
// Reads a gains file: the coefficients of each loop's gain surface in the paper's convention
// ([K_1 ... K_n, K_i], u = -K x + K_i e_I), one row per power of gamma:
//
//   name: paper
//   loops:
//     x_pitch:                        # K_x = K_0 + K_1 gamma_M + K_2 gamma_M^2
//       - [30.0, 17.7, 56.3, 9.9, 24.5]
//       - [11.4, 17.4, 54.8, 12.2, -3]
//       - [-6.6, -5.3, 46.3, 22.9, -3.3]
//
// Loop names, row lengths, at most 7 rows (degree 6) and |gain| <= kMaxGainMagnitude are
// checked (io::InputError with file, line and key).

#include <string>

#include "synth/control/gain_schedule.h"
#include "synth/io/yaml_node.h"

namespace ftc::config {

// The largest gain magnitude a gains file or a design configuration may give. The paper's
// gains are below 200 on models normalised by mass and inertia (eqs. 8-9); a gain of 1e6
// already puts closed-loop poles near 1e6 rad/s, beyond any actuator, and much larger values
// leave the closed-loop matrices without a significant digit.
inline constexpr double kMaxGainMagnitude = 1e6;

control::GainSchedule LoadGainsFile(const std::string& path);
control::GainSchedule ParseGains(const io::Node& root);

}  // namespace ftc::config
