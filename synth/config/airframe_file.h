#pragma once
// Reads an `airframe:` section (synth/airframe/airframe.h) with every key checked; every
// problem, the physically impossible airframes of synth/airframe/airframe_checks.h included,
// is an io::InputError naming the file, the line, the key and the value.
//
// In a design config the section is either inline or a path to a standalone airframe file,
// relative to the file that names it:
//
//   airframe: airframes/firefly_npnpnp.yaml
//
// A standalone airframe file (models/airframes/*.yaml) holds one top-level key, `airframe`:
//
//   airframe:
//     description: free text                 # optional
//     mass: 1.56779                           # kg
//     inertia: [0.0347563, 0.0458929, 0.0977] # kg m^2: [Ixx, Iyy, Izz] or 3 rows of 3
//                                             # (symmetric positive definite)
//     rotor:                                  # common to all rotors
//       thrust_coefficient: 8.54858e-06       # k_T, T = k_T w^2, N/(rad/s)^2
//       moment_constant: 0.016                # c = k_D/k_T (m); or drag_coefficient: k_D
//       speed_max: 838                        # rad/s; or speed_max_rpm: 10000
//       thrust_min: 0                         # N, optional (default 0)
//       thrust_max: 9.37                      # N, optional (default k_T speed_max^2)
//       time_constant: 0.0125                 # s, first-order motor lag
//     rotors:                                 # in the paper's numbering, FLU body frame
//       - {angle_deg: 30, arm_length: 0.215, spin: ccw}   # optional height: z (m)
//       - {position: [0.0, 0.215, 0.0], spin: P}           # or [x, y, z] (m)
//     moment_limits: [2.0, 2.0, 0.2]          # |L|, |M|, |N| (N m)
//     command_filter_tau: 0.01                # s, optional (default 0.01, section 3.4)
//     mrac:                                   # optional; defaults are the paper's (section 5)
//       gamma: [10, 1, 1, 10]                 # diag(Gamma)
//       q: [1, 1, 1, 0.5, 0.5, 0.5, 0.5, 5, 5, 5]  # diag(Q)
//       theta_max: 0.9                        # projection bound on each row of Theta-hat
//       projection_epsilon: 0.1
//
// spin: ccw or N (anticlockwise seen from above, reaction torque -c T_i), cw or P (+c T_i);
// the paper's layout letters, e.g. NPNPNP, read rotor by rotor.

#include <string>

#include "synth/airframe/airframe.h"
#include "synth/io/yaml_node.h"

namespace ftc::config {

// `node` is the value of an `airframe:` key: a mapping (the section itself) or a scalar path
// to a standalone airframe file, resolved against the folder of node.file().
airframe::Airframe ParseAirframe(const io::Node& node);

// A standalone airframe file (top-level key `airframe`, a mapping).
airframe::Airframe LoadAirframeFile(const std::string& path);
// The same from the file's root node (e.g. io::Node::LoadString(text, name)).
airframe::Airframe ParseAirframeFile(const io::Node& root);

// The hover check of airframe_checks.h (FindHoverProblems), which needs gravity; reports the
// first problem as an InputError at `node` (the `airframe:` value the airframe came from).
// The problem is reported in the file the airframe came from (the standalone file when `node`
// names one): at the mass when the vehicle is too heavy for every rotor, at thrust_min when it
// is above every rotor's hover thrust, else at the first rotor whose hover thrust is outside
// the limits.
void CheckAirframeHover(const io::Node& node, const airframe::Airframe& airframe, double gravity);

// What a generated header needs beyond FindAirframeProblems: a diagonal inertia (the runtime
// contract's kInertia[3]). Reported at the inertia key of the file the airframe came from.
void CheckAirframeForHeader(const io::Node& node, const airframe::Airframe& airframe);

}  // namespace ftc::config
