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
// Loop names and row lengths are checked (io::InputError with file, line and key).

#include <string>

#include "synth/control/gain_schedule.h"
#include "synth/io/yaml_node.h"

namespace ftc::config {

control::GainSchedule LoadGainsFile(const std::string& path);
control::GainSchedule ParseGains(const io::Node& root);

}  // namespace ftc::config
