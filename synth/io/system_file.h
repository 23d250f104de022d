#pragma once
// Reads a linear system from a YAML or JSON file:
//
//   A: [[0, 1], [-2, -3]]     # nx x nx, list of rows
//   B: [[0], [1]]             # nx x nu
//   C: [[1, 0]]               # ny x nx
//   D: [[0]]                  # ny x nu; optional, zero when omitted
//
// A flat list is one row. Unknown keys, non-numbers, ragged rows and inconsistent sizes are
// InputErrors naming the file, the line and the key.

#include <string>

#include "synth/io/yaml_node.h"
#include "synth/lti/state_space.h"

namespace ftc::io {

lti::StateSpace LoadSystemFile(const std::string& path);
lti::StateSpace ParseSystem(const Node& node);

}  // namespace ftc::io
