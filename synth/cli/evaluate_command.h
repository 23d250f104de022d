#pragma once
// `ftcsynth evaluate --config FILE --gains FILE [--json]`: scores a set of gains against the
// design problem of a configuration (design/evaluation.h) and prints the paper's Tables 2
// and 3 per loop, or one JSON object.

#include <string>

namespace ftc::cli {

// Throws io::InputError for bad files.
// When report_dir is set, the plots of the gains (synth/report/plots.h) are written there.
std::string RunEvaluateCommand(const std::string& config_path, const std::string& gains_path,
                               bool json, const std::string& report_dir = "");

}  // namespace ftc::cli
