#pragma once
// Reads a requirements file (e.g. requirements/medium_multicopter.yaml, the paper's Table 1)
// into plain goals::Requirement values. The schema (every key is checked; unknown keys are
// errors; docs/goals.md has the formulas):
//
//   name: medium multicopter          # optional
//   requirements:
//     - id: "1"                       # required, unique
//       type: tracking                # tracking | overshoot | poles | margins | gain
//       description: ...              # optional
//       loops: [x_pitch, y_roll, z]   # optional: where it applies (default: every loop)
//       hard: false                   # optional (default false: soft)
//       focus: [0, 0.1]               # optional frequency band, rad/s (default [0, inf))
//       # tracking:  from, to, response_time (s), dc_error (ratio), peak_error (default 1)
//       # overshoot: from, to, max_percent (0 < . < 100)
//       # poles:     min_damping (0..1), min_decay (>= 0), max_frequency (> 0, optional)
//       # margins:   at, gain_margin_db (> 0), phase_margin_deg (0 < . < 90)
//       # gain:      from, to, and either max_gain: {gains: [...], frequencies: [...]}
//       #            (systune's frd(gains, freqs), fitted to W ~ 1/max gain) or
//       #            weight: {zeros: [...], poles: [...], gain: k} (W given directly;
//       #            a complex root is written [re, im])
//
// Signal lists (from, to, at) are a name or a list of names, each a signal of every loop model
// the requirement applies to (synth/multicopter/loop_model.h: from an input or the analysis
// point, to an output or the analysis point, at the analysis point); loops are x_pitch,
// y_roll, z, psi. Magnitude limits, beyond which the weights and norms lose all precision in
// double arithmetic: frequencies (focus, profile, max_frequency, min_decay) <= 1e6 rad/s;
// profile and weight gains in [1e-10, 1e10]; |weight zero or pole| in [1e-6, 1e6] rad/s;
// response_time in [1e-3, 1e4] s; dc_error >= 1e-12; peak_error in [1e-12, 1e6]; poles need
// max_frequency > min_decay. Every problem is an io::InputError naming the file, line, key
// and value.

#include <string>
#include <vector>

#include "synth/goals/requirement.h"
#include "synth/io/yaml_node.h"

namespace ftc::config {

struct RequirementSet {
  std::string name;
  std::string file;
  std::vector<goals::Requirement> requirements;
};

RequirementSet LoadRequirements(const std::string& path);
RequirementSet ParseRequirements(const io::Node& root);

}  // namespace ftc::config
