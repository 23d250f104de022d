#pragma once
// The exit status of the three programs (ftcsynth, ftccodegen, ftcsim), one list. Each main
// maps its outcome to exactly one of these (docs/decisions.md, "Exit status"):
//   0 kExitSuccess   done (ftcsim: the run was simulated, whatever its verdict)
//   1 kExitFailed    the work failed on the user's problem: a synthesis that misses its goals
//                    or stability, or a numerical method that does not converge on the user's
//                    model (lti::NumericalError, which names the loop and the model)
//   2 kExitBadInput  bad input: command line, file, value, or an output path that cannot be
//                    written (io::InputError, std::system_error); nothing is written
//   3 kExitInternal  an internal error, a bug (a failed FTC_CHECK, synth/base/check.h, or any
//                    other exception)

#include <exception>
#include <string>

namespace ftc::io {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitFailed = 1,
  kExitBadInput = 2,
  kExitInternal = 3,
};

// What a program prints (one line, no newline) and returns for an exception that ends it:
//   io::InputError, std::system_error  "TOOL: error: WHAT"              kExitBadInput
//   lti::NumericalError                "TOOL: numerical failure: WHAT"  kExitFailed
//   anything else (ftc::InternalError) "TOOL: internal error: WHAT"     kExitInternal
// The one mapping of the three mains (they catch (...) and call this).
struct ErrorReport {
  ExitCode status = kExitInternal;
  std::string line;
};
ErrorReport ReportException(const std::string& tool, std::exception_ptr error);

}  // namespace ftc::io
