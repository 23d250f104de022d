#pragma once
// Text and JSON forms of an evaluation (design/evaluation.h): per loop, the goal values in
// the layout of the paper's Table 2 and the combined objective against gamma for the nominal
// and the scheduled controller in the layout of its Table 3.

#include <string>

#include "synth/design/evaluation.h"
#include "synth/io/json.h"

namespace ftc::report {

std::string FormatEvaluation(const design::Evaluation& e);
io::Json EvaluationJson(const design::Evaluation& e);

}  // namespace ftc::report
