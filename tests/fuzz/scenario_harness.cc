// The "scenario" fuzz target (harness.h): the simulation scenario loader on one text.
#include "sim/scenario.h"
#include "synth/io/input_error.h"
#include "tests/fuzz/harness.h"

namespace ftc::fuzz {

Outcome RunScenarioInput(const std::string& text) {
  Outcome out;
  try {
    sim::LoadScenarioString(text, FuzzInputName());
    ++out.accepted;
  } catch (const io::InputError&) {
    ++out.rejected;
  }
  return out;
}

}  // namespace ftc::fuzz
